using System.Reflection;
using System.Runtime.CompilerServices;

[assembly: AssemblyTitle("Manikin")]
[assembly: AssemblyDescription("manikin: statistical 3-D human bodies from body measurements (P/Invoke over libmanikin)")]
[assembly: AssemblyVersion("0.1.0.0")]
// The drift test checks the raw declarations (Manikin.Interop), which stay internal.
[assembly: InternalsVisibleTo("Manikin.Tests")]
