package manikin;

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

  public BodyItem item(int index) {
    Capi.mnk_body_item_info info = new Capi.mnk_body_item_info();
    info.version = Capi.MNK_BODY_ITEM_INFO_VERSION;
    ManikinException.check(Capi.mnk_body_item(handle.get(), index, info));
    return new BodyItem(info.id.getString(0, "UTF-8"), info.unit.getString(0, "UTF-8"), info.requested != 0,
        info.requested_value, info.target, info.achieved, info.status, info.message.getString(0, "UTF-8"));
  }

  /** Every item, in the model's measurement table order. */
  public List<BodyItem> items() {
    List<BodyItem> items = new ArrayList<>();
    for (int i = 0; i < itemCount(); ++i) items.add(item(i));
    return items;
  }
}
