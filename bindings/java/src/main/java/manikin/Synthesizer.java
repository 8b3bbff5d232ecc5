package manikin;

import com.sun.jna.Memory;
import com.sun.jna.Native;
import com.sun.jna.Pointer;
import com.sun.jna.ptr.PointerByReference;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import manikin.capi.Capi;

/**
 * Makes bodies from a model. Keeps working state: use one from one thread at a time (make one per
 * thread; they may share the model). The synthesizer keeps the shape model alive.
 */
public final class Synthesizer implements AutoCloseable {
  private final Handle handle;

  public Synthesizer(Model model) {
    PointerByReference out = new PointerByReference();
    ManikinException.check(Capi.mnk_synth_new(out, model.handle.get()));
    handle = new Handle(this, out.getValue(), Capi::mnk_synth_free);
  }

  @Override
  public void close() {
    handle.close();
  }

  public Body generate(Request request) {
    int n = request.ids.size();
    // mnk_synth_item { const char *id; double value; }: 16 bytes on 64-bit platforms.
    int stride = Native.POINTER_SIZE + 8;
    Memory items = n > 0 ? new Memory((long) stride * n) : null;
    List<Memory> ids = new ArrayList<>(n);
    for (int i = 0; i < n; ++i) {
      byte[] bytes = request.ids.get(i).getBytes(StandardCharsets.UTF_8);
      Memory id = new Memory(bytes.length + 1);
      id.write(0, bytes, 0, bytes.length);
      id.setByte(bytes.length, (byte) 0);
      ids.add(id);
      items.setPointer((long) stride * i, id);
      items.setDouble((long) stride * i + Native.POINTER_SIZE, request.values.get(i));
    }
    Capi.mnk_synth_request req = new Capi.mnk_synth_request();
    req.version = Capi.MNK_SYNTH_REQUEST_VERSION;
    req.gender = request.gender.value;
    req.items = items;
    req.item_count = n;
    req.completion = request.completion;
    req.extrapolation = request.extrapolation;
    req.refine_iterations = request.refineIterations;
    req.refine_tolerance = request.refineTolerance;
    req.blend = request.blend;
    PointerByReference out = new PointerByReference();
    int status = Capi.mnk_synth_generate(out, handle.get(), req);
    java.lang.ref.Reference.reachabilityFence(ids);  // the C call read the strings
    ManikinException.check(status);
    return new Body(out.getValue());
  }
}
