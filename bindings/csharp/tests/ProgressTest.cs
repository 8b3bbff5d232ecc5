// The progress delegate of Model.Build: called from C, kept alive for the whole call; returning
// false cancels (MNK_ECANCELLED), and an exception it throws cancels and comes back out unchanged.
using System;
using System.IO;
using Manikin;
using NUnit.Framework;

namespace Manikin.Tests {
  [TestFixture]
  public class ProgressTest {
    [Test]
    public void ProgressCancelsTheBuild() {
      var population = TestEnv.Get("MANIKIN_TEST_POPULATION");
      var shared = TestEnv.Get("MANIKIN_SHARED_DIR");
      var output = Path.Combine(Path.GetTempPath(), "manikin-csharp-progress-" + Guid.NewGuid() + ".mnk");
      string stage = null;
      var e = Assert.Throws<ManikinException>(() => Model.Build(population, shared, output, 1, (s, done, total) => {
        GC.Collect();  // the delegate must survive a collection during the call
        stage = s;
        return false;
      }));
      Assert.That(e.Code, Is.EqualTo(Status.Cancelled), e.Message);
      Assert.That(stage, Is.Not.Null.And.Not.Empty);

      var mine = new InvalidOperationException("host gave up");
      var thrown = Assert.Throws<InvalidOperationException>(() => Model.Build(population, shared, output, 1,
          (s, done, total) => { throw mine; }));
      Assert.That(thrown, Is.SameAs(mine));
      Assert.That(File.Exists(output), Is.False, "a cancelled build leaves no file");
    }
  }
}
