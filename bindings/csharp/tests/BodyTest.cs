// The C# binding against the real library and the default model: bodies bit-identical to the
// C API's, 8 threads sharing one model, every failure as a ManikinException with code and message.
using System;
using System.IO;
using System.Linq;
using System.Threading;
using Manikin;
using NUnit.Framework;

namespace Manikin.Tests {
  [TestFixture]
  public class BodyTest {
    [Test]
    public void BodyIsBitIdenticalToTheCApis() {
      using (var model = Model.Open(TestEnv.Get("MANIKIN_MODEL")))
      using (var synth = new Synthesizer(model))
      using (var body = synth.Generate(TestEnv.ReferenceRequest())) {
        var reference = TestEnv.ReferenceBits();
        Assert.That(reference.Length, Is.GreaterThan(13380 * 3));
        Assert.That(TestEnv.BodyBits(body).SequenceEqual(reference), "the body differs from the C API's");
        Assert.That(body.Gender, Is.EqualTo(Gender.Female));
        var stature = body.Items().First(i => i.Id == "stature");
        Assert.That(stature.Requested && Math.Abs(stature.Achieved - 1640) < 10, "stature " + stature.Achieved);
        using (var mesh = body.Mesh()) Assert.That(mesh.Validate().IsWatertight);
      }
    }

    [Test]
    public void EightThreadsSharingOneModelMakeIdenticalBodies() {
      var reference = TestEnv.ReferenceBits();
      using (var model = Model.Open(TestEnv.Get("MANIKIN_MODEL"))) {
        var results = new long[8][];
        var errors = new Exception[8];
        var threads = Enumerable.Range(0, 8).Select(t => new Thread(() => {
          try {
            using (var synth = new Synthesizer(model))
            using (var body = synth.Generate(TestEnv.ReferenceRequest())) results[t] = TestEnv.BodyBits(body);
          } catch (Exception e) {
            errors[t] = e;
          }
        })).ToList();
        threads.ForEach(t => t.Start());
        threads.ForEach(t => t.Join());
        for (int t = 0; t < 8; ++t) {
          Assert.That(errors[t], Is.Null, "thread " + t);
          Assert.That(results[t].SequenceEqual(reference), "thread " + t + "'s body differs from the C API's");
        }
      }
    }

    private static ManikinException Fails(int code, string words, TestDelegate call) {
      var e = Assert.Throws<ManikinException>(call);
      Assert.That(e.Code, Is.EqualTo(code), e.Message);
      Assert.That(e.Detail, Is.StringContaining(words));
      return e;
    }

    [Test]
    public void ErrorsCarryTheCStatusAndMessage() {
      var modelPath = TestEnv.Get("MANIKIN_MODEL");
      using (var model = Model.Open(modelPath))
      using (var synth = new Synthesizer(model)) {
        Fails(Status.NotFound, "no_such_item", () => synth.Generate(new Request(Gender.Male).Set("no_such_item", 1)));
        var e = Fails(Status.Range, "stature", () => synth.Generate(new Request(Gender.Male).Set("stature", 9000)));
        Assert.That(e.Message, Is.StringContaining("[")); // the code's name follows the detail
      }
      Fails(Status.Io, "/nonexistent/model.mnk", () => Model.Open("/nonexistent/model.mnk"));
      var bytes = File.ReadAllBytes(modelPath);
      var cut = Path.Combine(Path.GetTempPath(), "manikin-csharp-corrupt-" + System.Diagnostics.Process.GetCurrentProcess().Id + ".mnk");
      File.WriteAllBytes(cut, bytes.Take(bytes.Length / 2).ToArray());
      try {
        Fails(Status.Corrupt, "", () => Model.Open(cut));
      } finally {
        File.Delete(cut);
      }
    }

    [Test]
    public void MeshRoundTripsThroughArrays() {
      var vertices = new double[] { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
      var faces = new[] { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 };
      using (var mesh = new Mesh(vertices, faces)) {
        Assert.That(mesh.Vertices(), Is.EqualTo(vertices));
        Assert.That(mesh.Faces(), Is.EqualTo(faces));
        Assert.That(mesh.Validate().IsWatertight);
      }
      Fails(Status.InvalidArgument, "", () => new Mesh(vertices, new[] { 0, 1, 7 }).Dispose());
    }
  }
}
