package manikin;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.DoubleBuffer;
import java.nio.file.Files;
import java.nio.file.Paths;

/** What CTest passes: MANIKIN_MODEL, MANIKIN_REFERENCE_BODY, MANIKIN_C_LAYOUT. */
final class TestEnv {
  private TestEnv() {}

  static String get(String name) {
    String value = System.getenv(name);
    if (value == null || value.isEmpty()) throw new IllegalStateException(name + " must be set (CTest sets it)");
    return value;
  }

  /** The reference request of bindings/drift/reference_body.c. */
  static Request referenceRequest() {
    return new Request(Gender.FEMALE).set("age", 34).set("stature", 1640).set("hip_circumference", 1010);
  }

  /** What reference_body.c writes: vertices, then each item's target and achieved value. */
  static long[] bodyBits(Body body) {
    DoubleBuffer vertices;
    try (Mesh mesh = body.mesh()) {
      vertices = mesh.vertices();
    }
    int items = body.itemCount();
    long[] bits = new long[vertices.capacity() + 2 * items];
    for (int i = 0; i < vertices.capacity(); ++i) bits[i] = Double.doubleToRawLongBits(vertices.get(i));
    for (int i = 0; i < items; ++i) {
      BodyItem item = body.item(i);
      bits[vertices.capacity() + 2 * i] = Double.doubleToRawLongBits(item.target);
      bits[vertices.capacity() + 2 * i + 1] = Double.doubleToRawLongBits(item.achieved);
    }
    return bits;
  }

  static long[] referenceBits() throws IOException {
    ByteBuffer bytes = ByteBuffer.wrap(Files.readAllBytes(Paths.get(get("MANIKIN_REFERENCE_BODY"))))
        .order(ByteOrder.LITTLE_ENDIAN);
    long[] bits = new long[bytes.capacity() / 8];
    bytes.asLongBuffer().get(bits);
    return bits;
  }
}
