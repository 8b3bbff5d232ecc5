// No drift between Manikin.Interop.Native and the C library: every function the public headers
// declare or libmanikin.so exports is declared (and resolves), every struct's size and field
// offsets and every constant equal the C compiler's (bindings/drift/c-layout.sh's output).
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using Manikin.Interop;
using NUnit.Framework;

namespace Manikin.Tests {
  [TestFixture]
  public class DriftTest {
    private static List<string[]> Layout() {
      return File.ReadAllLines(TestEnv.Get("MANIKIN_C_LAYOUT"))
          .Select(l => l.Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries)).ToList();
    }

    private static IEnumerable<MethodInfo> Imports() {
      return typeof(Native).GetMethods(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public)
          .Where(m => m.GetCustomAttributes(typeof(DllImportAttribute), false).Length > 0);
    }

    [Test]
    public void EveryCFunctionIsDeclaredAndResolves() {
      var declared = new HashSet<string>(Imports().Select(m => m.Name));
      var wanted = new HashSet<string>(Layout().Where(l => l[0] == "function" || l[0] == "export").Select(l => l[1]));
      Assert.That(wanted.Count, Is.GreaterThan(100));
      var missing = wanted.Except(declared).OrderBy(s => s).ToList();
      Assert.That(missing, Is.Empty, "C functions missing from Native.cs: " + string.Join(", ", missing));
      var extra = declared.Except(wanted).ToList();
      Assert.That(extra, Is.Empty, "Native.cs declares functions the C API does not have: " + string.Join(", ", extra));
      foreach (var m in Imports()) Marshal.Prelink(m);  // throws when the entry point is missing
    }

    [Test]
    public void StructLayoutsMatchTheCCompiler() {
      var layout = Layout();
      var structs = layout.Where(l => l[0] == "struct").ToList();
      Assert.That(structs.Count, Is.GreaterThan(20));
      foreach (var s in structs) {
        var type = typeof(Native).Assembly.GetType("Manikin.Interop." + s[1]);
        Assert.That(type, Is.Not.Null, "struct " + s[1] + " is missing from Native.cs");
        Assert.That(Marshal.SizeOf(type), Is.EqualTo(int.Parse(s[2])), "size of " + s[1]);
        var cFields = layout.Where(l => l[0] == "field" && l[1] == s[1]).Select(l => l[2] + "@" + l[3]).ToList();
        var fields = type.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic)
            .Select(f => f.Name + "@" + Marshal.OffsetOf(type, f.Name)).ToList();
        Assert.That(fields, Is.EqualTo(cFields), "fields and offsets of " + s[1]);
      }
      var known = new HashSet<string>(structs.Select(s => s[1]));
      var extra = typeof(Native).Assembly.GetTypes()
          .Where(t => t.Namespace == "Manikin.Interop" && t.IsValueType && t.Name.StartsWith("mnk_") && !known.Contains(t.Name))
          .Select(t => t.Name).ToList();
      Assert.That(extra, Is.Empty, "Native.cs declares structs the C API does not have");
    }

    [Test]
    public void ConstantsMatchTheCCompiler() {
      var mine = typeof(Native).GetFields(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public)
          .Where(f => f.IsLiteral && f.Name.StartsWith("MNK_"))
          .ToDictionary(f => f.Name, f => Convert.ToInt64(f.GetRawConstantValue()));
      var theirs = Layout().Where(l => l[0] == "constant").ToDictionary(l => l[1], l => long.Parse(l[2]));
      foreach (var c in theirs) {
        Assert.That(mine.ContainsKey(c.Key), "constant " + c.Key + " is missing from Native.cs");
        Assert.That(mine[c.Key], Is.EqualTo(c.Value), "constant " + c.Key);
      }
      Assert.That(mine.Count, Is.EqualTo(theirs.Count), "Native.cs declares constants the C API does not have");
    }
  }
}
