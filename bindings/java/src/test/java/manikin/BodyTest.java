package manikin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import manikin.capi.Capi;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

/**
 * The Java binding against the real library and the default model: bodies bit-identical to the C
 * API's, 8 threads sharing one model, every failure as a ManikinException with code and message.
 */
class BodyTest {
  @Test
  void bodyIsBitIdenticalToTheCApis() throws Exception {
    long[] reference = TestEnv.referenceBits();
    assertTrue(reference.length > 13380 * 3);
    try (Model model = Model.open(TestEnv.get("MANIKIN_MODEL"));
         Synthesizer synth = new Synthesizer(model);
         Body body = synth.generate(TestEnv.referenceRequest())) {
      assertTrue(Arrays.equals(reference, TestEnv.bodyBits(body)), "the body differs from the C API's");
      assertEquals(Gender.FEMALE, body.gender());
      BodyItem stature = body.items().stream().filter(i -> i.id.equals("stature")).findFirst().get();
      assertTrue(stature.requested && Math.abs(stature.achieved - 1640) < 10, "stature " + stature.achieved);
      try (Mesh mesh = body.mesh()) {
        assertTrue(mesh.isWatertight());
      }
    }
  }

  @Test
  void eightThreadsSharingOneModelMakeIdenticalBodies() throws Exception {
    long[] reference = TestEnv.referenceBits();
    ExecutorService pool = Executors.newFixedThreadPool(8);
    try (Model model = Model.open(TestEnv.get("MANIKIN_MODEL"))) {
      List<Future<long[]>> results = new ArrayList<>();
      for (int t = 0; t < 8; ++t)
        results.add(pool.submit(() -> {
          try (Synthesizer synth = new Synthesizer(model); Body body = synth.generate(TestEnv.referenceRequest())) {
            return TestEnv.bodyBits(body);
          }
        }));
      for (Future<long[]> r : results) assertTrue(Arrays.equals(reference, r.get()), "a thread's body differs");
    } finally {
      pool.shutdown();
    }
  }

  private static ManikinException fails(int code, String words, Executable call) {
    ManikinException e = assertThrows(ManikinException.class, call);
    assertEquals(code, e.code(), e.getMessage());
    assertTrue(e.detail().contains(words), e.detail() + " should name " + words);
    return e;
  }

  @Test
  void errorsCarryTheCStatusAndMessage() throws Exception {
    String modelPath = TestEnv.get("MANIKIN_MODEL");
    try (Model model = Model.open(modelPath); Synthesizer synth = new Synthesizer(model)) {
      fails(Capi.MNK_ENOTFOUND, "no_such_item", () -> synth.generate(new Request(Gender.MALE).set("no_such_item", 1)));
      ManikinException e =
          fails(Capi.MNK_ERANGE, "stature", () -> synth.generate(new Request(Gender.MALE).set("stature", 9000)));
      assertTrue(e.getMessage().contains("["), "the code's name follows the detail");
    }
    fails(Capi.MNK_EIO, "/nonexistent/model.mnk", () -> Model.open("/nonexistent/model.mnk"));
    byte[] bytes = Files.readAllBytes(Paths.get(modelPath));
    Path cut = Files.createTempFile("manikin-java-corrupt-", ".mnk");
    try {
      Files.write(cut, Arrays.copyOf(bytes, bytes.length / 2));
      fails(Capi.MNK_ECORRUPT, "", () -> Model.open(cut.toString()));
    } finally {
      Files.delete(cut);
    }
  }

  @Test
  void meshRoundTripsThroughDirectBuffers() {
    double[] vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    int[] faces = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    try (Mesh mesh = new Mesh(vertices, faces)) {
      double[] v = new double[vertices.length];
      mesh.vertices().get(v);
      assertArrayEquals(vertices, v);
      int[] f = new int[faces.length];
      mesh.faces().get(f);
      assertArrayEquals(faces, f);
      assertTrue(mesh.isWatertight());
      assertTrue(mesh.vertices().isDirect());
    }
    fails(Capi.MNK_EINVAL, "", () -> new Mesh(vertices, new int[] {0, 1, 7}).close());
    Mesh closed = new Mesh(vertices, faces);
    closed.close();
    assertThrows(IllegalStateException.class, closed::vertexCount);
  }
}
