// Errors and the small marshalling helpers every wrapper uses.
using System;
using System.Runtime.InteropServices;
using System.Text;
using Manikin.Interop;

namespace Manikin {
  /// <summary>A failed C call: the MNK_E* status code and mnk_error_last()'s message.</summary>
  public class ManikinException : Exception {
    public int Code { get; private set; }
    /// <summary>The library's message without the code name.</summary>
    public string Detail { get; private set; }

    public ManikinException(int code, string detail)
        : base(detail + " [" + Utf8.Read(Native.mnk_strerror(code)) + "]") {
      Code = code;
      Detail = detail;
    }

    /// <summary>Throws for any status but MNK_OK, with the calling thread's last error.</summary>
    internal static void Check(int status) {
      if (status == Native.MNK_OK) return;
      var last = (mnk_error)Marshal.PtrToStructure(Native.mnk_error_last(), typeof(mnk_error));
      throw new ManikinException(status, Utf8.Read(last.message));
    }
  }

  /// <summary>The status codes of manikin/common.h.</summary>
  public static class Status {
    public const int Ok = Native.MNK_OK;
    public const int Error = Native.MNK_ERROR;
    public const int InvalidArgument = Native.MNK_EINVAL;
    public const int NoMemory = Native.MNK_ENOMEM;
    public const int BufferTooSmall = Native.MNK_EBUFS;
    public const int Io = Native.MNK_EIO;
    public const int Parse = Native.MNK_EPARSE;
    public const int Format = Native.MNK_EFORMAT;
    public const int Mesh = Native.MNK_EMESH;
    public const int Topology = Native.MNK_ETOPOLOGY;
    public const int Solver = Native.MNK_ESOLVER;
    public const int NoConvergence = Native.MNK_ENOCONV;
    public const int Range = Native.MNK_ERANGE;
    public const int Version = Native.MNK_EVERSION;
    public const int Corrupt = Native.MNK_ECORRUPT;
    public const int NotFound = Native.MNK_ENOTFOUND;
    public const int Cancelled = Native.MNK_ECANCELLED;
    public const int Internal = Native.MNK_EINTERNAL;
  }

  /// <summary>UTF-8 strings across the boundary (the same on Mono and .NET).</summary>
  internal static class Utf8 {
    /// <summary>A NUL-terminated UTF-8 copy; a NUL inside is refused like the C API would.</summary>
    internal static byte[] Z(string s) {
      if (s == null) throw new ArgumentNullException("s");
      if (s.IndexOf('\0') >= 0) throw new ManikinException(Native.MNK_EINVAL, "string contains a NUL character");
      var bytes = new byte[Encoding.UTF8.GetByteCount(s) + 1];
      Encoding.UTF8.GetBytes(s, 0, s.Length, bytes, 0);
      return bytes;
    }

    /// <summary>A copy of a borrowed NUL-terminated UTF-8 string ("" for NULL).</summary>
    internal static string Read(IntPtr p) {
      if (p == IntPtr.Zero) return "";
      int n = 0;
      while (Marshal.ReadByte(p, n) != 0) ++n;
      var bytes = new byte[n];
      Marshal.Copy(p, bytes, 0, n);
      return Encoding.UTF8.GetString(bytes);
    }

    /// <summary>The string in a filled char buffer (up to its NUL).</summary>
    internal static string FromBuffer(byte[] buffer) {
      int n = Array.IndexOf(buffer, (byte)0);
      return Encoding.UTF8.GetString(buffer, 0, n < 0 ? buffer.Length : n);
    }
  }

  /// <summary>Caller buffers: ask for the size, then copy into one managed array.</summary>
  internal static class Buffers {
    internal delegate int SizedCall<T>(T[] buffer, UIntPtr capacity, out UIntPtr needed);

    internal static T[] Fill<T>(SizedCall<T> call) {
      UIntPtr needed;
      int status = call(null, UIntPtr.Zero, out needed);
      if (status != Native.MNK_EBUFS) {
        ManikinException.Check(status);
        return new T[0];
      }
      var buffer = new T[(long)needed.ToUInt64()];
      ManikinException.Check(call(buffer, needed, out needed));
      return buffer;
    }

    internal static string FillString(SizedCall<byte> call) {
      return Utf8.FromBuffer(Fill(call));
    }

    internal static UIntPtr Size(long n) { return new UIntPtr((ulong)n); }
    internal static long Count(UIntPtr n) { return (long)n.ToUInt64(); }
  }
}
