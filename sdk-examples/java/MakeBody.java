// manikin SDK example: a body from a few measurements (the same program as sdk-examples/c/make_body.c).
//   java -cp manikin.jar:/usr/share/java/jna.jar:. MakeBody models/default.mnk female body.stl age=34 stature=1640
import java.util.Locale;
import manikin.Body;
import manikin.BodyItem;
import manikin.Gender;
import manikin.ManikinException;
import manikin.Mesh;
import manikin.Model;
import manikin.Request;
import manikin.Synthesizer;

public final class MakeBody {
  public static void main(String[] args) {
    if (args.length < 3 || !(args[1].equals("female") || args[1].equals("male"))) {
      System.err.println("usage: MakeBody MODEL female|male OUT.stl [ITEM=VALUE ...]");
      System.exit(2);
    }
    Request request = new Request(args[1].equals("male") ? Gender.MALE : Gender.FEMALE);
    for (int i = 3; i < args.length; ++i) {
      String[] parts = args[i].split("=");
      if (parts.length != 2) {
        System.err.println("not ITEM=VALUE: " + args[i]);
        System.exit(2);
      }
      request.set(parts[0], Double.parseDouble(parts[1]));
    }
    try (Model model = Model.open(args[0]);
         Synthesizer synth = new Synthesizer(model);
         Body body = synth.generate(request)) {
      System.out.println(String.format(Locale.ROOT, "%-28s %10s %10s %10s  %s", "item", "requested", "target",
          "achieved", "unit"));
      for (BodyItem item : body.items()) {
        if (Double.isNaN(item.target)) continue; // gender
        String requested = item.requested ? String.format(Locale.ROOT, "%.1f", item.requestedValue) : "-";
        System.out.println(String.format(Locale.ROOT, "%-28s %10s %10.1f %10.1f  %s", item.id, requested,
            item.target, item.achieved, item.unit));
      }
      try (Mesh mesh = body.mesh()) {
        mesh.write(args[2]);
        System.out.println("wrote " + args[2] + ": " + mesh.vertexCount() + " vertices, " + mesh.faceCount()
            + " triangles");
      }
    } catch (ManikinException e) {
      System.err.println("manikin: " + e.getMessage());
      System.exit(1);
    }
  }
}
