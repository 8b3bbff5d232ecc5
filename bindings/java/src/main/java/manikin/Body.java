package manikin;

import com.sun.jna.Memory;
import com.sun.jna.Pointer;
import com.sun.jna.ptr.PointerByReference;
import java.util.ArrayList;
import java.util.List;
import manikin.capi.Capi;

/** A made body. Immutable: any number of threads may read one. */
public final class Body implements AutoCloseable {
  private final Handle handle;

  Body(Pointer raw) {
    handle = new Handle(this, raw, Capi::mnk_body_free);
  }

  @Override
  public void close() {
    handle.close();
  }

  public Gender gender() {
    return Capi.mnk_body_gender(handle.get()) == 1 ? Gender.MALE : Gender.FEMALE;
  }

  /** A copy of the body's mesh (template topology, mm, Y up, floor at y = 0). */
  public Mesh mesh() {
    PointerByReference out = new PointerByReference();
    ManikinException.check(Capi.mnk_body_mesh(out, handle.get()));
    return new Mesh(out.getValue());
  }

  public int itemCount() {
    return (int) Capi.mnk_body_item_count(handle.get());
  }

  /** The layout of mnk_body_item_info (as JNA computes it; the drift test checks it). */
  private static final Capi.mnk_body_item_info LAYOUT = new Capi.mnk_body_item_info();
  private static final long ID = LAYOUT.offsetOf("id"), UNIT = LAYOUT.offsetOf("unit"),
      REQUESTED = LAYOUT.offsetOf("requested"), REQUESTED_VALUE = LAYOUT.offsetOf("requested_value"),
      TARGET = LAYOUT.offsetOf("target"), ACHIEVED = LAYOUT.offsetOf("achieved"),
      STATUS = LAYOUT.offsetOf("status"), MESSAGE = LAYOUT.offsetOf("message");
  /** One info buffer per thread: a body may be read by many threads at once. */
  private static final ThreadLocal<Memory> INFO = ThreadLocal.withInitial(() -> new Memory(LAYOUT.size()));

  public BodyItem item(int index) {
    Memory info = INFO.get();
    info.setInt(0, Capi.MNK_BODY_ITEM_INFO_VERSION);
    ManikinException.check(Capi.mnk_body_item(handle.get(), index, info));
    return new BodyItem(info.getPointer(ID).getString(0, "UTF-8"), info.getPointer(UNIT).getString(0, "UTF-8"),
        info.getInt(REQUESTED) != 0, info.getDouble(REQUESTED_VALUE), info.getDouble(TARGET),
        info.getDouble(ACHIEVED), info.getInt(STATUS), info.getPointer(MESSAGE).getString(0, "UTF-8"));
  }

  /** Every item, in the model's measurement table order. */
  public List<BodyItem> items() {
    List<BodyItem> items = new ArrayList<>();
    for (int i = 0; i < itemCount(); ++i) items.add(item(i));
    return items;
  }
}
