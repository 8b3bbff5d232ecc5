package manikin;

/** One item of a body: requested, target and achieved values. */
public final class BodyItem {
  public final String id;
  public final String unit;
  public final boolean requested;
  /** NaN when not requested. */
  public final double requestedValue;
  public final double target;
  /** NaN unless status is MNK_ITEM_OK (0). */
  public final double achieved;
  public final int status;
  public final String message;

  BodyItem(String id, String unit, boolean requested, double requestedValue, double target, double achieved,
           int status, String message) {
    this.id = id;
    this.unit = unit;
    this.requested = requested;
    this.requestedValue = requestedValue;
    this.target = target;
    this.achieved = achieved;
    this.status = status;
    this.message = message;
  }
}
