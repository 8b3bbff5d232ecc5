package manikin;

/** The gender of a body (values are the C API's mnk_gender). */
public enum Gender {
  FEMALE(0),
  MALE(1);

  final int value;

  Gender(int value) {
    this.value = value;
  }
}
