// Bodies from body sizes (manikin/synth.h).
using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using Manikin.Interop;

namespace Manikin {
  public enum Completion { Gaussian = 0, LocalAverage = 1 }
  public enum Blend { Iic = 0, Linear = 1 }

  /// <summary>A body request: the gender and any subset of the model's size items. The knobs
  /// start at the C defaults (mnk_synth_request_init).</summary>
  public sealed class Request {
    private readonly List<KeyValuePair<string, double>> items = new List<KeyValuePair<string, double>>();
    public Gender Gender { get; set; }
    public Completion Completion { get; set; }
    public double Extrapolation { get; set; }
    public int RefineIterations { get; set; }
    public double RefineTolerance { get; set; }
    public Blend Blend { get; set; }

    public Request(Gender gender) {
      var raw = new mnk_synth_request();
      ManikinException.Check(Native.mnk_synth_request_init(ref raw, Native.MNK_SYNTH_REQUEST_VERSION));
      Gender = gender;
      Completion = (Completion)raw.completion;
      Extrapolation = raw.extrapolation;
      RefineIterations = raw.refine_iterations;
      RefineTolerance = raw.refine_tolerance;
      Blend = (Blend)raw.blend;
    }

    /// <summary>Adds one requested size (item id, value in the item's unit).</summary>
    public Request Set(string id, double value) {
      items.Add(new KeyValuePair<string, double>(id, value));
      return this;
    }

    public IList<KeyValuePair<string, double>> Items { get { return items; } }
  }

  /// <summary>Makes bodies from a model. Keeps working state: use one from one thread at a time
  /// (make one per thread; they may share the model).</summary>
  public sealed class Synthesizer : IDisposable {
    private readonly SynthHandle handle;

    /// <summary>The synthesizer keeps the shape model alive: the model may be disposed first.</summary>
    public Synthesizer(Model model) {
      ManikinException.Check(Native.mnk_synth_new(out handle, model.Handle));
    }

    public void Dispose() { handle.Dispose(); }

    public Body Generate(Request request) {
      int n = request.Items.Count;
      var pins = new List<GCHandle>(n + 1);
      try {
        var raw = new mnk_synth_item[n];
        for (int i = 0; i < n; ++i) {
          var id = GCHandle.Alloc(Utf8.Z(request.Items[i].Key), GCHandleType.Pinned);
          pins.Add(id);
          raw[i].id = id.AddrOfPinnedObject();
          raw[i].value = request.Items[i].Value;
        }
        var array = GCHandle.Alloc(raw, GCHandleType.Pinned);
        pins.Add(array);
        var req = new mnk_synth_request {
          version = Native.MNK_SYNTH_REQUEST_VERSION,
          gender = (int)request.Gender,
          items = n > 0 ? array.AddrOfPinnedObject() : IntPtr.Zero,
          item_count = Buffers.Size(n),
          completion = (int)request.Completion,
          extrapolation = request.Extrapolation,
          refine_iterations = request.RefineIterations,
          refine_tolerance = request.RefineTolerance,
          blend = (int)request.Blend
        };
        BodyHandle body;
        ManikinException.Check(Native.mnk_synth_generate(out body, handle, ref req));
        return new Body(body);
      } finally {
        foreach (var pin in pins) pin.Free();
      }
    }
  }

  /// <summary>One item of a body: requested, target and achieved values.</summary>
  public sealed class BodyItem {
    public string Id { get; internal set; }
    public string Unit { get; internal set; }
    public bool Requested { get; internal set; }
    /// <summary>NaN when not requested.</summary>
    public double RequestedValue { get; internal set; }
    public double Target { get; internal set; }
    /// <summary>NaN unless Status is MNK_ITEM_OK (0).</summary>
    public double Achieved { get; internal set; }
    public int Status { get; internal set; }
    public string Message { get; internal set; }
  }

  public sealed class Landmark {
    public string Id { get; internal set; }
    public double[] Position { get; internal set; }
  }

  /// <summary>A made body. Immutable: any number of threads may read one.</summary>
  public sealed class Body : IDisposable {
    private readonly BodyHandle handle;

    internal Body(BodyHandle handle) { this.handle = handle; }

    public void Dispose() { handle.Dispose(); }

    public Gender Gender { get { return (Gender)Native.mnk_body_gender(handle); } }

    /// <summary>A copy of the body's mesh (template topology, mm, Y up, floor at y = 0).</summary>
    public Mesh Mesh() {
      MeshHandle mesh;
      ManikinException.Check(Native.mnk_body_mesh(out mesh, handle));
      return new Mesh(mesh);
    }

    public int ItemCount { get { return (int)Buffers.Count(Native.mnk_body_item_count(handle)); } }

    public BodyItem Item(int index) {
      var info = new mnk_body_item_info { version = Native.MNK_BODY_ITEM_INFO_VERSION };
      ManikinException.Check(Native.mnk_body_item(handle, Buffers.Size(index), ref info));
      return new BodyItem {
        Id = Utf8.Read(info.id), Unit = Utf8.Read(info.unit), Requested = info.requested != 0,
        RequestedValue = info.requested_value, Target = info.target, Achieved = info.achieved,
        Status = info.status, Message = Utf8.Read(info.message)
      };
    }

    /// <summary>Every item, in the model's measurement table order.</summary>
    public IList<BodyItem> Items() {
      var items = new List<BodyItem>();
      for (int i = 0; i < ItemCount; ++i) items.Add(Item(i));
      return items;
    }

    /// <summary>The template's landmarks placed on this body.</summary>
    public IList<Landmark> Landmarks() {
      var marks = new List<Landmark>();
      long n = Buffers.Count(Native.mnk_body_landmark_count(handle));
      for (long i = 0; i < n; ++i) {
        var info = new mnk_body_landmark_info();
        ManikinException.Check(Native.mnk_body_landmark_info_init(ref info, Native.MNK_BODY_LANDMARK_INFO_VERSION));
        ManikinException.Check(Native.mnk_body_landmark(handle, Buffers.Size(i), ref info));
        marks.Add(new Landmark { Id = Utf8.Read(info.id), Position = info.position });
      }
      return marks;
    }
  }
}
