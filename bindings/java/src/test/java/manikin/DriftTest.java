package manikin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.jna.NativeLibrary;
import java.io.IOException;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Collectors;
import manikin.capi.Capi;
import org.junit.jupiter.api.Test;

/**
 * No drift between manikin.capi.Capi and the C library: every function the public headers declare
 * or libmanikin.so exports is declared (and bound: Native.register resolves each one), every
 * struct's size and field offsets and every constant equal the C compiler's.
 */
class DriftTest {
  private static List<String[]> layout() throws IOException {
    return Files.readAllLines(Paths.get(TestEnv.get("MANIKIN_C_LAYOUT"))).stream()
        .map(l -> l.trim().split("\\s+")).collect(Collectors.toList());
  }

  @Test
  void everyCFunctionIsDeclaredAndBound() throws IOException {
    Set<String> declared = new TreeSet<>();
    for (Method m : Capi.class.getDeclaredMethods())
      if (Modifier.isNative(m.getModifiers())) declared.add(m.getName());
    Set<String> wanted = layout().stream().filter(l -> l[0].equals("function") || l[0].equals("export"))
        .map(l -> l[1]).collect(Collectors.toCollection(TreeSet::new));
    assertTrue(wanted.size() > 100, "the C layout lists only " + wanted.size() + " functions");
    Set<String> missing = new TreeSet<>(wanted);
    missing.removeAll(declared);
    assertTrue(missing.isEmpty(), "C functions missing from Capi.java: " + missing);
    Set<String> extra = new TreeSet<>(declared);
    extra.removeAll(wanted);
    assertTrue(extra.isEmpty(), "Capi.java declares functions the C API does not have: " + extra);
    NativeLibrary lib = NativeLibrary.getInstance("manikin");
    for (String name : declared) assertNotNull(lib.getFunction(name), name);
  }

  @Test
  void structLayoutsMatchTheCCompiler() throws Exception {
    List<String[]> layout = layout();
    Map<String, Class<?>> mine = new TreeMap<>();
    for (Class<?> c : Capi.class.getDeclaredClasses())
      if (Capi.CStruct.class.isAssignableFrom(c) && c != Capi.CStruct.class) mine.put(c.getSimpleName(), c);
    int structs = 0;
    for (String[] s : layout) {
      if (!s[0].equals("struct")) continue;
      ++structs;
      Class<?> type = mine.remove(s[1]);
      assertNotNull(type, "struct " + s[1] + " is missing from Capi.java");
      Capi.CStruct instance = (Capi.CStruct) type.getDeclaredConstructor().newInstance();
      assertEquals(Integer.parseInt(s[2]), instance.size(), "size of " + s[1]);
      List<String> cFields = new ArrayList<>();
      for (String[] f : layout)
        if (f[0].equals("field") && f[1].equals(s[1])) cFields.add(f[2] + "@" + f[3]);
      List<String> fields = new ArrayList<>();
      for (String f : instance.fields()) fields.add(f + "@" + instance.offsetOf(f));
      assertEquals(cFields, fields, "fields and offsets of " + s[1]);
    }
    assertTrue(structs > 20);
    assertTrue(mine.isEmpty(), "Capi.java declares structs the C API does not have: " + mine.keySet());
  }

  @Test
  void constantsMatchTheCCompiler() throws Exception {
    Map<String, Long> mine = new TreeMap<>();
    for (Field f : Capi.class.getDeclaredFields())
      if (Modifier.isStatic(f.getModifiers()) && f.getName().startsWith("MNK_"))
        mine.put(f.getName(), ((Number) f.get(null)).longValue());
    int count = 0;
    for (String[] c : layout()) {
      if (!c[0].equals("constant")) continue;
      ++count;
      assertEquals(Long.valueOf(c[2]), mine.get(c[1]), "constant " + c[1]);
    }
    assertEquals(count, mine.size(), "Capi.java declares constants the C API does not have");
  }
}
