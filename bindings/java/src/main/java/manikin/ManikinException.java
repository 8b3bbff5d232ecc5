package manikin;

import manikin.capi.Capi;

/** A failed C call: the MNK_E* status code and mnk_error_last()'s message. */
public class ManikinException extends RuntimeException {
  private static final long serialVersionUID = 1L;
  private final int code;
  private final String detail;

  public ManikinException(int code, String detail) {
    super(detail + " [" + Capi.mnk_strerror(code) + "]");
    this.code = code;
    this.detail = detail;
  }

  /** The MNK_E* status code (Capi.MNK_EINVAL, ...). */
  public int code() {
    return code;
  }

  /** The library's message without the code name. */
  public String detail() {
    return detail;
  }

  /** Throws for any status but MNK_OK, with the calling thread's last error. */
  static void check(int status) {
    if (status == Capi.MNK_OK) return;
    // mnk_error { int code; const char *message; }: the message pointer follows the int.
    com.sun.jna.Pointer last = Capi.mnk_error_last();
    com.sun.jna.Pointer message = last.getPointer(com.sun.jna.Native.POINTER_SIZE);
    throw new ManikinException(status, message == null ? "" : message.getString(0, "UTF-8"));
  }
}
