package manikin;

import java.util.ArrayList;
import java.util.List;
import manikin.capi.Capi;

/**
 * A body request: the gender and any subset of the model's size items. The knobs start at the C
 * defaults (mnk_synth_request_init).
 */
public final class Request {
  final Gender gender;
  final List<String> ids = new ArrayList<>();
  final List<Double> values = new ArrayList<>();
  /** mnk_completion: 0 Gaussian (default), 1 local average. */
  public int completion;
  public double extrapolation;
  public int refineIterations;
  public double refineTolerance;
  /** mnk_blend: 0 IIC (default), 1 linear. */
  public int blend;

  public Request(Gender gender) {
    this.gender = gender;
    Capi.mnk_synth_request raw = new Capi.mnk_synth_request();
    ManikinException.check(Capi.mnk_synth_request_init(raw, Capi.MNK_SYNTH_REQUEST_VERSION));
    completion = raw.completion;
    extrapolation = raw.extrapolation;
    refineIterations = raw.refine_iterations;
    refineTolerance = raw.refine_tolerance;
    blend = raw.blend;
  }

  /** Adds one requested size (item id, value in the item's unit). */
  public Request set(String id, double value) {
    ids.add(id);
    values.add(value);
    return this;
  }
}
