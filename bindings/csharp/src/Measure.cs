// The template body and the virtual tape measure (manikin/measure.h).
using System;
using System.Collections.Generic;
using Manikin.Interop;

namespace Manikin {
  /// <summary>The template body from the shared data folder. Immutable.</summary>
  public sealed class Template : IDisposable {
    internal readonly TemplateHandle Handle;

    /// <summary>Loads the template from sharedDir (the folder holding data/makehuman-hm08).</summary>
    public Template(string sharedDir) {
      ManikinException.Check(Native.mnk_template_load(out Handle, Utf8.Z(sharedDir)));
    }

    public void Dispose() { Handle.Dispose(); }

    /// <summary>A copy of the template mesh (Y up).</summary>
    public Mesh Mesh() {
      MeshHandle mesh;
      ManikinException.Check(Native.mnk_template_mesh(out mesh, Handle, 0));
      return new Mesh(mesh);
    }
  }

  /// <summary>One measured item.</summary>
  public sealed class ItemValue {
    public string Id { get; internal set; }
    /// <summary>NaN unless Status is MNK_ITEM_OK (0).</summary>
    public double Value { get; internal set; }
    public int Status { get; internal set; }
    public string Message { get; internal set; }
  }

  /// <summary>The tape measure for bodies of the template's topology. Immutable.</summary>
  public sealed class Tape : IDisposable {
    private readonly TapeHandle handle;

    public Tape(Template template) {
      var opts = new mnk_tape_options();
      ManikinException.Check(Native.mnk_tape_options_init(ref opts, Native.MNK_TAPE_OPTIONS_VERSION));
      ManikinException.Check(Native.mnk_tape_new(out handle, template.Handle, ref opts));
    }

    public void Dispose() { handle.Dispose(); }

    /// <summary>Measures every item on body.</summary>
    public IList<ItemValue> Measure(Mesh body) {
      long n = Buffers.Count(Native.mnk_tape_item_count(handle));
      var values = new mnk_item_value[n];
      ManikinException.Check(Native.mnk_tape_measure(handle, body.Handle, null, Buffers.Size(n), values));
      var result = new List<ItemValue>();
      for (long i = 0; i < n; ++i) {
        mnk_item_info info;
        ManikinException.Check(Native.mnk_tape_item_info(handle, Buffers.Size(i), out info));
        result.Add(new ItemValue { Id = Utf8.Read(info.id), Value = values[i].value, Status = values[i].status,
                                   Message = Utf8.FromBuffer(values[i].message) });
      }
      return result;
    }
  }
}
