package manikin;

import com.sun.jna.Pointer;
import com.sun.jna.ptr.DoubleByReference;
import com.sun.jna.ptr.LongByReference;
import com.sun.jna.ptr.PointerByReference;
import manikin.capi.Capi;

/** An open model file. Immutable: share one among any number of threads. */
public final class Model implements AutoCloseable {
  final Handle handle;

  private Model(Pointer raw) {
    handle = new Handle(this, raw, Capi::mnk_model_free);
  }

  /** Opens and verifies a model file (every section checksum is checked). */
  public static Model open(String path) {
    PointerByReference out = new PointerByReference();
    ManikinException.check(Capi.mnk_model_open(out, path, null));
    return new Model(out.getValue());
  }

  @Override
  public void close() {
    handle.close();
  }

  public boolean hasShape() {
    return Capi.mnk_model_has_shape(handle.get()) != 0;
  }

  /** Verifies every section not verified yet. */
  public void verify() {
    ManikinException.check(Capi.mnk_model_verify(handle.get()));
  }

  /** The ids of the size items a request may give ("age" first, then the measured items). */
  public java.util.List<String> itemIds() {
    java.util.List<String> ids = new java.util.ArrayList<>();
    long n = Capi.mnk_model_item_count(handle.get());
    for (long i = 0; i < n; ++i) {
      Capi.mnk_model_item_info info = new Capi.mnk_model_item_info();
      info.version = Capi.MNK_MODEL_ITEM_INFO_VERSION;
      ManikinException.check(Capi.mnk_model_item_describe(handle.get(), i, info));
      ids.add(info.id.getString(0, "UTF-8"));
    }
    return ids;
  }

  /** The accepted {min, max} of item id for gender, in the item's unit. */
  public double[] itemRange(Gender gender, String id) {
    DoubleByReference min = new DoubleByReference();
    DoubleByReference max = new DoubleByReference();
    ManikinException.check(Capi.mnk_model_item_range(handle.get(), gender.value, id, min, max));
    return new double[] {min.getValue(), max.getValue()};
  }

  /** The number of sample bodies the model learned gender from. */
  public long sampleCount(Gender gender) {
    LongByReference n = new LongByReference();
    ManikinException.check(Capi.mnk_model_sample_count(handle.get(), gender.value, n));
    return n.getValue();
  }
}
