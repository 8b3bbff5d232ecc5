// Model files (manikin/model.h).
using System;
using System.Collections.Generic;
using Manikin.Interop;

namespace Manikin {
  public enum Gender { Female = 0, Male = 1 }

  /// <summary>A size item a request may give.</summary>
  public sealed class ItemInfo {
    public string Id { get; internal set; }
    public string Name { get; internal set; }
    public string Unit { get; internal set; }
    /// <summary>ISO 20685 maximum allowable error; 0 when the item has none.</summary>
    public double IsoLimitMm { get; internal set; }
  }

  /// <summary>Progress of a long call: return false to cancel it.</summary>
  public delegate bool Progress(string stage, ulong done, ulong total);

  /// <summary>An open model file. Immutable: share one among any number of threads.</summary>
  public sealed class Model : IDisposable {
    internal readonly ModelHandle Handle;

    private Model(ModelHandle handle) { Handle = handle; }

    /// <summary>Opens and verifies a model file (every section checksum is checked).</summary>
    public static Model Open(string path) {
      var opts = new mnk_model_options();
      ManikinException.Check(Native.mnk_model_options_init(ref opts, Native.MNK_MODEL_OPTIONS_VERSION));
      ModelHandle handle;
      int status = Native.mnk_model_open(out handle, Utf8.Z(path), ref opts);
      ManikinException.Check(status);
      return new Model(handle);
    }

    public void Dispose() { Handle.Dispose(); }

    public bool HasShape { get { return Native.mnk_model_has_shape(Handle) != 0; } }

    /// <summary>Verifies every section not verified yet.</summary>
    public void Verify() { ManikinException.Check(Native.mnk_model_verify(Handle)); }

    public Version FormatVersion {
      get {
        uint major, minor;
        ManikinException.Check(Native.mnk_model_format_version(Handle, out major, out minor));
        return new Version((int)major, (int)minor);
      }
    }

    /// <summary>The names of the file's sections, in file order.</summary>
    public IList<string> SectionNames() {
      var names = new List<string>();
      long n = Buffers.Count(Native.mnk_model_section_count(Handle));
      for (long i = 0; i < n; ++i) {
        var index = Buffers.Size(i);
        names.Add(Buffers.FillString((byte[] b, UIntPtr c, out UIntPtr need) =>
            Native.mnk_model_section_name(Handle, index, b, c, out need)));
      }
      return names;
    }

    /// <summary>The provenance value of key.</summary>
    public string Provenance(string key) {
      var k = Utf8.Z(key);
      return Buffers.FillString((byte[] b, UIntPtr c, out UIntPtr need) =>
          Native.mnk_model_provenance_value(Handle, k, b, c, out need));
    }

    /// <summary>The size items a request may give ("age" first, then the measured items).</summary>
    public IList<ItemInfo> Items() {
      var items = new List<ItemInfo>();
      long n = Buffers.Count(Native.mnk_model_item_count(Handle));
      for (long i = 0; i < n; ++i) {
        var info = new mnk_model_item_info();
        ManikinException.Check(Native.mnk_model_item_info_init(ref info, Native.MNK_MODEL_ITEM_INFO_VERSION));
        ManikinException.Check(Native.mnk_model_item_describe(Handle, Buffers.Size(i), ref info));
        items.Add(new ItemInfo { Id = Utf8.Read(info.id), Name = Utf8.Read(info.name), Unit = Utf8.Read(info.unit),
                                 IsoLimitMm = info.iso_limit_mm });
      }
      return items;
    }

    /// <summary>The accepted range of item id for gender, in the item's unit.</summary>
    public void ItemRange(Gender gender, string id, out double min, out double max) {
      ManikinException.Check(Native.mnk_model_item_range(Handle, (int)gender, Utf8.Z(id), out min, out max));
    }

    public long SampleCount(Gender gender) {
      UIntPtr n;
      ManikinException.Check(Native.mnk_model_sample_count(Handle, (int)gender, out n));
      return Buffers.Count(n);
    }

    /// <summary>Builds a shape model file from a population file (mnk_model_build, default
    /// options but threads). The progress delegate is kept alive for the whole call.</summary>
    public static void Build(string populationPath, string sharedDir, string outputPath, uint threads,
                             Progress progress) {
      var opts = new mnk_model_build_options();
      ManikinException.Check(Native.mnk_model_build_options_init(ref opts, Native.MNK_MODEL_BUILD_OPTIONS_VERSION));
      opts.threads = threads;
      mnk_progress_cb callback = null;
      Exception thrown = null;  // no managed exception may unwind through the C library
      if (progress != null) {
        callback = (stage, done, total, payload) => {
          try {
            return progress(Utf8.Read(stage), done, total) ? 0 : 1;
          } catch (Exception e) {
            thrown = e;
            return 1;
          }
        };
        opts.progress = System.Runtime.InteropServices.Marshal.GetFunctionPointerForDelegate(callback);
      }
      int status = Native.mnk_model_build(Utf8.Z(populationPath), Utf8.Z(sharedDir), Utf8.Z(outputPath), ref opts);
      GC.KeepAlive(callback);  // the library calls it until mnk_model_build returns
      if (thrown != null) throw thrown;
      ManikinException.Check(status);
    }
  }

  public static class Library {
    /// <summary>The version of the library actually loaded ("MAJOR.MINOR.PATCH").</summary>
    public static string Version { get { return Utf8.Read(Native.mnk_version()); } }
    /// <summary>The loaded library's build configuration, e.g. "sparse=CHOLMOD".</summary>
    public static string BuildInfo { get { return Utf8.Read(Native.mnk_build_info()); } }
  }
}
