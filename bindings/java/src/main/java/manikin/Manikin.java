package manikin;

import manikin.capi.Capi;

/** The loaded library. */
public final class Manikin {
  private Manikin() {}

  /** The version of the library actually loaded ("MAJOR.MINOR.PATCH"). */
  public static String version() {
    return Capi.mnk_version();
  }

  /** The loaded library's build configuration, e.g. "sparse=CHOLMOD". */
  public static String buildInfo() {
    return Capi.mnk_build_info();
  }
}
