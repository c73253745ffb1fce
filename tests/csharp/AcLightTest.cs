// The C# binding (bindings/csharp/AcLight.cs) against an installed libaclight, run by mono
// (tests/csharp/run_csharp.cmake). Expected numbers are worked out by hand from the documented
// behaviour; the lighting ones are those of tests/capi/capi_test.c, whose comments carry the
// derivation.
//
// Arguments: --layout FILE (the C offsets printed by layout.c), --lib-dir DIR (where the loaded
// libaclight must come from), --version X.Y.Z, --scratch DIR, --static-lights yes|no (whether
// the installed header declares aclight_bake_static_lights).
using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.InteropServices;
using AcLight;

static class AcLightTest {
  static int passed_, failed_;

  static void Check(bool ok, string what) {
    if (ok) {
      ++passed_;
    } else {
      ++failed_;
      Console.Error.WriteLine("FAILED: " + what);
    }
  }

  static void Near(double actual, double expected, double tol, string what) {
    Check(Math.Abs(actual - expected) <= tol, what + " = " + actual.ToString("R") + ", expected " +
                                                  expected.ToString("R") + " (tol " + tol + ")");
  }

  static T Throws<T>(Action action, string what)
      where T : Exception {
    try {
      action();
    } catch (T e) {
      ++passed_;
      return e;
    } catch (Exception e) {
      ++failed_;
      Console.Error.WriteLine("FAILED: " + what + ": threw " + e.GetType().Name + " (" + e.Message +
                              "), expected " + typeof(T).Name);
      return null;
    }
    ++failed_;
    Console.Error.WriteLine("FAILED: " + what + ": no exception, expected " + typeof(T).Name);
    return null;
  }

  // The test's own view of the C error text, to compare AcLightException.Message with.
  [DllImport("aclight", CallingConvention = CallingConvention.Cdecl)]
  static extern IntPtr aclight_last_error();

  static string NativeLastError() {
    IntPtr p = aclight_last_error();
    var bytes = new List<byte>();
    for (int i = 0;; ++i) {
      byte b = Marshal.ReadByte(p, i);
      if (b == 0)
        break;
      bytes.Add(b);
    }
    return System.Text.Encoding.UTF8.GetString(bytes.ToArray());
  }

  // An AcLightException from `action` whose message is aclight_last_error() and names `needle`.
  static void ThrowsAcLight(Action action, string needle, string what) {
    var e = Throws<AcLightException>(action, what);
    if (e == null)
      return;
    string native = NativeLastError();  // no aclight call since the failing one
    Check(e.Message == native,
          what + ": message \"" + e.Message + "\" is aclight_last_error \"" + native + "\"");
    Check(e.Message.Contains(needle),
          what + ": message \"" + e.Message + "\" names \"" + needle + "\"");
  }

  // ---- ABI: every marshalled struct matches the C layout, field by field. ----
  static void TestLayout(string layoutFile, bool staticLights) {
    var types = new Dictionary<string, Type> {
      { "Lighting", typeof(Lighting) },
      { "Rgb8", typeof(Rgb8) },
      { "Vec3", typeof(Vec3) },
      { "Model", typeof(Model) },
      { "UboLayout", typeof(UboLayout) },
      { "StaticLight", typeof(StaticLight) },
      { "CalendarTime", typeof(CalendarTime) },
      { "SkyObject", typeof(SkyObject) },
      { "ObjectAmbient", typeof(ObjectAmbient) },
      { "SkySettings", typeof(SkySettings) },
    };
    var seen = new Dictionary<string, int>();
    foreach (string line in File.ReadAllLines(layoutFile)) {
      string[] w = line.Split(' ');
      if (w.Length != 3)
        continue;
      Type t = types[w[0]];
      long expected = long.Parse(w[2]);
      if (w[1] == "*") {
        long size = t.IsEnum ? Marshal.SizeOf(Enum.GetUnderlyingType(t)) : Marshal.SizeOf(t);
        Check(size == expected, w[0] + " size " + size + " == C " + expected);
      } else {
        long offset = Marshal.OffsetOf(t, w[1]).ToInt64();
        Check(offset == expected, w[0] + "." + w[1] + " offset " + offset + " == C " + expected);
        seen[w[0]] = (seen.ContainsKey(w[0]) ? seen[w[0]] : 0) + 1;
      }
    }
    // Every public field of the C# structs has a C counterpart (none added on one side only).
    Check(seen.ContainsKey("Lighting") && seen["Lighting"] == typeof(Lighting).GetFields().Length,
          "every Lighting field is in the C layout");
    foreach (string name in new[] { "CalendarTime", "SkyObject", "ObjectAmbient", "SkySettings" }) {
      Check(seen.ContainsKey(name) && seen[name] == types[name].GetFields().Length,
            "every " + name + " field is in the C layout");
    }
    Check(seen.ContainsKey("StaticLight") == staticLights,
          "StaticLight layout present iff the header has it");
    if (staticLights) {
      Check(seen.ContainsKey("StaticLight") &&
                seen["StaticLight"] == typeof(StaticLight).GetFields().Length,
            "every StaticLight field is in the C layout");
    }
  }

  // ---- The loaded library is the installed one, found the documented way. ----
  static void TestLibrary(string libDir, string version) {
    Check(Library.Version == version, "Library.Version " + Library.Version + " == " + version);
    string[] v = version.Split('.');
    Check(Library.VersionNumber ==
              uint.Parse(v[0]) * 10000 + uint.Parse(v[1]) * 100 + uint.Parse(v[2]),
          "Library.VersionNumber " + Library.VersionNumber);
    var mapped = new HashSet<string>();
    foreach (string line in File.ReadAllLines("/proc/self/maps")) {
      int slash = line.IndexOf('/');
      if (slash >= 0 && Path.GetFileName(line.Substring(slash)).StartsWith("libaclight.so")) {
        mapped.Add(line.Substring(slash));
      }
    }
    Check(mapped.Count > 0, "libaclight.so is mapped");
    foreach (string path in mapped) {
      Check(Path.GetDirectoryName(path) == libDir,
            "libaclight mapped from " + path + ", expected " + libDir);
    }
  }

  // Builtin "Sunny" noon (tests/capi/capi_test.c check_noon): every field, so every offset
  // carries its value across.
  static void CheckNoon(Lighting l, string what) {
    Near(l.AmbientLevel, 0.35f, 0.0, what + " AmbientLevel");
    Check(l.AmbientColor.Equals(new Rgb8(230, 230, 255)), what + " AmbientColor " + l.AmbientColor);
    Check(l.SunColor.Equals(new Rgb8(250, 215, 151)), what + " SunColor " + l.SunColor);
    Near(l.Sun.X, 0.295585185, 2e-7, what + " Sun.X");
    Near(l.Sun.Y, 0.0, 1e-7, what + " Sun.Y");
    Near(l.Sun.Z, 0.708457053, 2e-7, what + " Sun.Z");
    Check(l.FogEnabled == 1, what + " FogEnabled");
    Near(l.FogMin, 150.0, 0.0, what + " FogMin");
    Near(l.FogMax, 2400.0, 0.0, what + " FogMax");
    Check(l.FogColor.Equals(new Rgb8(195, 200, 220)), what + " FogColor " + l.FogColor);
    Near(l.T, 0.5, 0.0, what + " T");
  }

  static void TestSkyAndLight() {
    using (Region region = Region.Open("builtin")) {
      Check(region.DayGroupCount >= 1, "DayGroupCount " + region.DayGroupCount);
      Lighting noon = region.SkyAt(0, 0.5f);
      Check(noon.DayGroup == 0, "SkyAt(0, 0.5).DayGroup");
      CheckNoon(noon, "SkyAt(0, 0.5)");

      // The retail numbers of the issue: a flat normal at noon of builtin Sunny, retail terrain
      // (L_c = min(1, C_c/255·max(0, N·S) + L·A_c/255)), bytes truncated.
      float[] up = { 0f, 0f, 1f };
      float[] rgb = Vertices.Light(noon, Model.RetailTerrain, up);
      Check(rgb.Length == 3, "Light returns 3 floats per vertex");
      Near(rgb[0], 1.0, 1e-6, "noon flat r");
      Near(rgb[1], 0.913013, 1e-6, "noon flat g");
      Near(rgb[2], 0.769518, 1e-6, "noon flat b");
      byte[] rgba = Vertices.LightRgba8(noon, Model.RetailTerrain, up);
      Check(
          rgba.Length == 4 && rgba[0] == 255 && rgba[1] == 232 && rgba[2] == 196 && rgba[3] == 255,
          "noon flat bytes (255, 232, 196, 255): " + string.Join(",", rgba));

      // Tilted and facing away (capi_test.c): (1, 0.943078876, 0.790633857) and the ambient alone.
      float[] three = { 0f, 0f, 1f, 0.6f, 0f, 0.8f, -1f, 0f, 0f };
      rgb = Vertices.Light(noon, Model.RetailTerrain, three);
      double[] expect = { 1.0,         0.913012862, 0.76951772,  1.0,        0.943078876,
                          0.790633857, 0.315686285, 0.315686285, 0.349999994 };
      for (int i = 0; i < 9; ++i) Near(rgb[i], expect[i], 1e-6, "three normals [" + i + "]");

      // Many normals in one call give what one call per vertex gives, bit for bit, every model.
      const int n = 500;
      var normals = new float[3 * n];
      for (int i = 0; i < n; ++i) {
        double z = 1.0 - 2.0 * (i + 0.5) / n, r = Math.Sqrt(1.0 - z * z),
               phi = i * 2.399963229728653;
        normals[3 * i] = (float)(r * Math.Cos(phi));
        normals[3 * i + 1] = (float)(r * Math.Sin(phi));
        normals[3 * i + 2] = (float)z;
      }
      foreach (Model m in Enum.GetValues(typeof(Model))) {
        float[] all = Vertices.Light(noon, m, normals);
        byte[] allBytes = Vertices.LightRgba8(noon, m, normals);
        var one = new float[3];
        var oneOut = new float[3];
        var oneBytes = new byte[4];
        int mismatches = 0;
        for (int i = 0; i < n; ++i) {
          Array.Copy(normals, 3 * i, one, 0, 3);
          Vertices.Light(noon, m, one, oneOut);
          Vertices.LightRgba8(noon, m, one, oneBytes);
          for (int c = 0; c < 3; ++c) {
            if (oneOut[c] != all[3 * i + c] || float.IsNaN(all[3 * i + c]))
              ++mismatches;
          }
          for (int c = 0; c < 4; ++c) {
            if (oneBytes[c] != allBytes[4 * i + c])
              ++mismatches;
          }
        }
        Check(mismatches == 0,
              m + ": " + n + " normals in one call == one call each (" + mismatches + " differ)");
      }
      Check(Vertices.Light(noon, Model.Seed, new float[0]).Length == 0, "no vertices, no colours");

      // Server time goes through the calendar: the same as SkyAt of the group and t it reports.
      Lighting atTime = region.SkyAtTime(123456.0);
      Lighting atT = region.SkyAt(atTime.DayGroup, atTime.T);
      Check(atTime.Sun.Equals(atT.Sun) && atTime.AmbientLevel == atT.AmbientLevel &&
                atTime.SunColor.Equals(atT.SunColor),
            "SkyAtTime == SkyAt(its DayGroup, its T)");
      Lighting calendar = region.SkyAt(-1, 0.5f);
      Check(calendar.DayGroup >= 0 && calendar.DayGroup < region.DayGroupCount,
            "SkyAt(-1) picks a group");

      Check(Library.ModelFromName("legacy-mesh") == Model.LegacyMesh, "ModelFromName legacy-mesh");
      Check(Library.ModelFromName("retail-terrain") == Model.RetailTerrain,
            "ModelFromName retail-terrain");
    }
  }

  static void TestErrors(string scratch) {
    const string missing = "/nonexistent/dir/region.json";
    ThrowsAcLight(() => Region.Open(missing), missing, "Open(missing file)");
    ThrowsAcLight(() => Region.Open(missing), "aclight_region_open",
                  "Open(missing file) names the function");
    string garbage = Path.Combine(scratch, "csharp_garbage.json");
    File.WriteAllText(garbage, "{ \"id\": 318767104, \"land_defs\": [ this is not json");
    ThrowsAcLight(() => Region.Open(garbage), "aclight_region_open", "Open(not JSON)");
    File.Delete(garbage);
    Throws<ArgumentNullException>(() => Region.Open(null), "Open(null)");
    ThrowsAcLight(() => Library.ModelFromName("no-such-model"), "no-such-model",
                  "ModelFromName(unknown)");

    Region region = Region.Open("builtin");
    Lighting l = region.SkyAt(0, 0.5f);
    float[] up = { 0f, 0f, 1f };
    ThrowsAcLight(() => region.SkyAt(9999, 0.5f), "aclight_sky_at", "SkyAt(no such group)");
    ThrowsAcLight(() => region.SkyAt(-2, 0.5f), "day_group -2", "SkyAt(-2)");
    ThrowsAcLight(() => region.SkyAt(0, float.NaN), "t is not a finite number", "SkyAt(NaN)");
    ThrowsAcLight(() => region.SkyAtTime(double.PositiveInfinity), "server_seconds",
                  "SkyAtTime(inf)");
    ThrowsAcLight(() => Vertices.Light(l, (Model)77, up), "unknown model 77", "Light(model 77)");
    ThrowsAcLight(() => Vertices.LightRgba8(l, (Model)(-1), up), "unknown model -1",
                  "LightRgba8(model -1)");
    ThrowsAcLight(() => Ubo.Bytes(l, (Model)6, UboLayout.B), "unknown model 6",
                  "Ubo.Bytes(model 6)");
    ThrowsAcLight(() => Ubo.Bytes(l, Model.Seed, (UboLayout)5), "unknown layout 5",
                  "Ubo.Bytes(layout 5)");
    ThrowsAcLight(() => Ubo.Write(l, Model.Seed, UboLayout.B, new byte[Ubo.Size - 1]), "capacity",
                  "Ubo.Write(short buffer)");
    Throws<ArgumentNullException>(() => Vertices.Light(l, Model.Seed, null), "Light(null)");
    Throws<ArgumentException>(() => Vertices.Light(l, Model.Seed, new float[4]), "Light(4 floats)");
    Throws<ArgumentException>(() => Vertices.LightRgba8(l, Model.Seed, up, new byte[3]),
                              "LightRgba8(short)");
    Throws<ArgumentNullException>(() => new Clock(null), "Clock(null)");

    // Disposed objects: ObjectDisposedException, never a call with a freed pointer; Dispose twice.
    Clock clock = new Clock(region);
    region.Dispose();
    region.Dispose();
    Throws<ObjectDisposedException>(() => region.SkyAt(0, 0.5f), "SkyAt after Dispose");
    Throws<ObjectDisposedException>(() => region.SkyAtTime(0.0), "SkyAtTime after Dispose");
    Throws<ObjectDisposedException>(() => { int unused = region.DayGroupCount; },
                                    "DayGroupCount after Dispose");
    Throws<ObjectDisposedException>(() => new Clock(region), "Clock(disposed region)");
    Check(clock.Advance(10.0), "a clock outlives its region (it holds a copy)");
    clock.Dispose();
    clock.Dispose();
    Throws<ObjectDisposedException>(() => clock.Advance(20.0), "Advance after Dispose");
    Throws<ObjectDisposedException>(() => { Lighting unused = clock.Lighting; },
                                    "Lighting after Dispose");
    Throws<ObjectDisposedException>(() => clock.SetAlwaysDaylight(true),
                                    "SetAlwaysDaylight after Dispose");
    Throws<ObjectDisposedException>(() => clock.SetEnvirons(1), "SetEnvirons after Dispose");
  }

  // SkyClock cadence (capi_test.c test_clock): a tick when now ≥ next_tick (3 s), a relight when
  // now > next_light_tick (20 s), both starting at 0.
  static void TestClock() {
    Region region = Region.Open("builtin");
    using (Clock clock = new Clock(region)) {
      region.Dispose();
      Check(clock.Advance(10.0), "first frame relights");
      Check(!clock.Advance(11.0), "11 < next tick 13: no relight");
      Check(!clock.Advance(13.0), "tick at 13, but 13 <= next light tick 30");
      Check(clock.Advance(31.0), "31 > 30: relight");

      clock.SetAlwaysDaylight(true);
      Check(clock.Advance(32.0), "always daylight relights on the next frame");
      Lighting l = clock.Lighting;
      Near(l.T, 0.5, 0.0, "always daylight: T");
      using (Region again = Region.Open("builtin")) {
        Lighting noon = again.SkyAt(l.DayGroup, 0.5f);
        Check(l.Sun.Equals(noon.Sun) && l.SunColor.Equals(noon.SunColor) &&
                  l.AmbientColor.Equals(noon.AmbientColor) && l.AmbientLevel == noon.AmbientLevel,
              "always daylight: the noon lighting of the day group");
      }
      clock.SetAlwaysDaylight(false);

      // Environs: 105 is a sound (no change); 1 is ambient 0.4, colour 0x96 red, reached after
      // 25 transition steps.
      Check(!clock.SetEnvirons(105), "environs 105 changes nothing");
      Check(clock.SetEnvirons(1), "environs 1 applies");
      for (double now = 40.0; now < 640.0; now += 1.0) clock.Advance(now);
      l = clock.Lighting;
      Near(l.AmbientLevel, 0.4f, 0.0, "environs 1: AmbientLevel");
      Check(l.AmbientColor.Equals(new Rgb8(0x96, 0, 0)),
            "environs 1: AmbientColor " + l.AmbientColor);
      ThrowsAcLight(() => clock.Advance(double.NaN), "aclight_clock_advance", "Advance(NaN)");
    }
  }

  // The std140 SceneLightingUbo (docs/gpu.md): cell_ambient @0, lights[0] @16 (dir_and_range,
  // color_and_intensity), ndotl_floor @272, ceiling @276, light_count @280, layout @284,
  // fog_color @288, fog_params @304; 320 bytes.
  static float F(byte[] b, int offset) { return BitConverter.ToSingle(b, offset); }

  static void TestUbo() {
    Check(Ubo.Size == 320, "Ubo.Size " + Ubo.Size);
    Lighting noon;
    using (Region region = Region.Open("builtin")) noon = region.SkyAt(0, 0.5f);
    byte[] b = Ubo.Bytes(noon, Model.RetailTerrain, UboLayout.B);
    Check(b.Length == Ubo.Size, "Ubo.Bytes length");
    // Layout B: the ambient multiplied, 0.35·(230, 230, 255)/255, and .w = 1 light (the sun).
    Near(F(b, 0), 0.315686285, 1e-6, "B cell_ambient.r");
    Near(F(b, 4), 0.315686285, 1e-6, "B cell_ambient.g");
    Near(F(b, 8), 0.349999994, 1e-6, "B cell_ambient.b");
    Near(F(b, 12), 1.0, 0.0, "B cell_ambient.w (light count)");
    // The sun slot: retail terrain dots N with the sun vector itself, range 0 (directional),
    // colour = sun bytes / 255, intensity 1.
    Check(F(b, 16) == noon.Sun.X && F(b, 20) == noon.Sun.Y && F(b, 24) == noon.Sun.Z,
          "B light 0 = SkyAt's Sun");
    Near(F(b, 28), 0.0, 0.0, "B light 0 range");
    Near(F(b, 32), 250 / 255.0, 1e-6, "B light 0 r");
    Near(F(b, 36), 215 / 255.0, 1e-6, "B light 0 g");
    Near(F(b, 40), 151 / 255.0, 1e-6, "B light 0 b");
    Near(F(b, 44), 1.0, 0.0, "B light 0 intensity");
    Near(F(b, 272), 0.0, 0.0, "B ndotl_floor (retail terrain: max(0, N·S))");
    Near(F(b, 276), 1.0, 0.0, "B ceiling");
    Check(BitConverter.ToInt32(b, 280) == 1, "B light_count");
    Check(BitConverter.ToInt32(b, 284) == 1, "B layout");
    Near(F(b, 288), 195 / 255.0, 1e-6, "B fog r");
    Near(F(b, 292), 200 / 255.0, 1e-6, "B fog g");
    Near(F(b, 296), 220 / 255.0, 1e-6, "B fog b");
    Near(F(b, 304), 150.0, 0.0, "B fog min");
    Near(F(b, 308), 2400.0, 0.0, "B fog max");
    Near(F(b, 312), 1.0, 0.0, "B fog enabled");
    // Layout A: the unmultiplied colour and the brightness in .w.
    byte[] a = Ubo.Bytes(noon, Model.RetailTerrain, UboLayout.A);
    Near(F(a, 0), 230 / 255.0, 1e-6, "A cell_ambient.r");
    Near(F(a, 8), 1.0, 1e-6, "A cell_ambient.b");
    Near(F(a, 12), 0.35, 1e-7, "A cell_ambient.w (ambient level)");
    Check(BitConverter.ToInt32(a, 284) == 0, "A layout");
    var into = new byte[Ubo.Size + 16];
    Ubo.Write(noon, Model.RetailTerrain, UboLayout.B, into);
    bool same = true;
    for (int i = 0; i < b.Length; ++i) same &= into[i] == b[i];
    Check(same, "Ubo.Write == Ubo.Bytes");
  }

  static StaticLight Directional(Vec3 dir, Vec3 color, float intensity) {
    return new StaticLight { Type = StaticLightType.Directional, Direction = dir, Color = color,
                             Intensity = intensity };
  }

  static StaticLight Point(Vec3 pos, Vec3 color, float intensity, float falloff) {
    return new StaticLight { Type = StaticLightType.Point, Position = pos, Color = color,
                             Intensity = intensity, Falloff = falloff };
  }

  static void CheckBake(StaticLight[] lights, byte[] expect, string what) {
    // Two vertices at the origin: normal up, normal down.
    float[] positions = { 0f, 0f, 0f, 0f, 0f, 0f };
    float[] normals = { 0f, 0f, 1f, 0f, 0f, -1f };
    byte[] got = StaticLights.Bake(positions, normals, lights);
    bool ok = got.Length == expect.Length;
    for (int i = 0; ok && i < got.Length; ++i) ok = got[i] == expect[i];
    Check(ok, what + ": " + string.Join(",", got) + ", expected " + string.Join(",", expect));
  }

  // The static bake (D3DPolyRender::SetStaticLightingVertexColors, docs/interior.md "The
  // static-light bake", worked by hand): per vertex r = g = b = 0; directional adds
  // color·(L·N·intensity) when L·N > 0; point: D = Lpos − V, range = falloff·1.3, s = (N·D +
  // 0.5·dist)/1.5, a = s/dist (dist² ≤ 1) else s/(dist²·dist), w = a·(1 − dist/range)·intensity,
  // add min(w·c, c); spot ignored; clamp 0..1, bytes truncated, alpha 255.
  static void TestStaticLights(bool available) {
    var white = new Vec3(1f, 1f, 1f);
    var warm = new Vec3(1f, 0.5f, 0.25f);
    var up = new Vec3(0f, 0f, 1f);
    if (!available) {
      // The C API of this build has no bake: the wrapper says so, as an AcLightException.
      var e = Throws<AcLightException>(
          () => StaticLights.Bake(new float[3], new float[3], new StaticLight[0]),
          "Bake without the entry point");
      if (e != null)
        Check(e.Message.Contains("aclight_bake_static_lights"), "message names the entry point");
      Console.WriteLine("static lights: not in this C API, Bake checked to throw");
      return;
    }
    // Directional toward +z, intensity 0.5: up gets (0.5, 0.25, 0.125)·255 = (127.5, 63.75,
    // 31.875) → (127, 63, 31); down has L·N = −1 → nothing.
    CheckBake(new[] { Directional(up, warm, 0.5f) }, new byte[] { 127, 63, 31, 255, 0, 0, 0, 255 },
              "directional");
    // Point at (0, 0, 2), falloff 10: dist 2, range 13, N·D = 2, s = (2 + 1)/1.5 = 2, dist² = 4 >
    // 1 → a = 2/8 = 0.25, w = 0.25·(1 − 2/13) = 0.2115385 → 53.94 → 53. Down: s = (−2 + 1)/1.5 < 0.
    CheckBake(new[] { Point(new Vec3(0f, 0f, 2f), white, 1f, 10f) },
              new byte[] { 53, 53, 53, 255, 0, 0, 0, 255 }, "point at distance 2");
    // Point at (0, 0, 0.5): dist² = 0.25 ≤ 1 → a = s/dist; s = (0.5 + 0.25)/1.5 = 0.5, a = 1,
    // w = 1 − 0.5/13 = 0.9615385; min(w·c, c)·255 = (245.19, 122.60, 61.30) → (245, 122, 61).
    CheckBake(new[] { Point(new Vec3(0f, 0f, 0.5f), warm, 1f, 10f) },
              new byte[] { 245, 122, 61, 255, 0, 0, 0, 255 }, "point at distance 0.5");
    // Out of range (dist 20 ≥ 13), a spot light (ignored), two directional lights summing to 2
    // (clamped to 1 → 255).
    CheckBake(new[] { Point(new Vec3(0f, 0f, 20f), white, 1f, 10f) },
              new byte[] { 0, 0, 0, 255, 0, 0, 0, 255 }, "point out of range");
    var spot = Point(new Vec3(0f, 0f, 2f), white, 1f, 10f);
    spot.Type = StaticLightType.Spot;
    spot.Direction = new Vec3(0f, 0f, -1f);
    spot.ConeAngle = 1f;
    CheckBake(new[] { spot }, new byte[] { 0, 0, 0, 255, 0, 0, 0, 255 }, "spot ignored");
    CheckBake(new[] { Directional(up, white, 1f), Directional(up, white, 1f) },
              new byte[] { 255, 255, 255, 255, 0, 0, 0, 255 }, "clamped sum");
    Throws<ArgumentException>(
        () => StaticLights.Bake(new float[6], new float[3], new StaticLight[0]),
        "Bake(normals shorter than positions)");
    Throws<ArgumentNullException>(() => StaticLights.Bake(new float[3], new float[3], null),
                                  "Bake(null lights)");
  }

  // ---- Calendar, sun angles, sky objects, settings (docs/c-api.md; numbers as in
  // tests/capi/capi_sky_state_test.c, worked by hand there). ----
  static void TestCalendarAndSkyState() {
    using (Region region = Region.Open("builtin")) {
      // 14478210 s: 1900.5 days after the zero time: year 15, day 100, Midsong, group 10.
      CalendarTime c = region.CalendarAt(14478210.0);
      Check(c.Year == 15 && c.Day == 100 && c.Season == 3 && c.Hour == 8 && c.IsNight == 0 &&
                c.DayGroup == 10 && c.T == 0.5f && c.TimeOfDayBegin == 14474400.0,
            "CalendarAt(14478210)");
      Check(region.DateString(14478210.0) == "Leafdawning 11, 15 P.Y.",
            "DateString " + region.DateString(14478210.0));
      Check(region.HourName(c.Hour) == "Midsong", "HourName(8)");
      Check(region.SeasonName(c.Season) == "Leafdawning", "SeasonName(3)");
      ThrowsAcLight(() => region.HourName(16), "hour 16 out of range", "HourName(16)");

      // Sunny at t 0.5: heading 90, pitch 20 + 70·(0.5 − 0.27)/(0.61 − 0.27).
      double heading, pitch;
      region.SunAngles(0, 0.5f, out heading, out pitch);
      Near(heading, 90.0, 1e-9, "SunAngles heading");
      Near(pitch, 67.352938, 1e-4, "SunAngles pitch");

      SkyObject[] objects = region.SkyObjects(0, 0.5f);
      Check(objects.Length == 7, "7 sky objects");
      Check(objects[0].GfxId == 0x01001348u && objects[1].GfxId == 0u,
            "the sun shown, the amber moon hidden at noon");
      Check(objects[5].TexVelocityX == -0.013f && objects[5].TexVelocityY == 0.013f,
            "cloud band scroll");

      // Environs 1 settled: level 0.4, colour (150, 0, 0) verbatim; enclosed: 0.2 white.
      var settings = new SkySettings();
      settings.Environs = 1;
      ObjectAmbient o;
      Lighting l = region.SkyAt(0, 0.5f, settings, out o);
      Check(l.AmbientLevel == 0.4f && l.AmbientColor.Equals(new Rgb8(150, 0, 0)) &&
                o.Color.Equals(new Rgb8(150, 0, 0)),
            "environs 1");
      settings = new SkySettings();
      settings.EnclosedCell = 1;
      region.SkyAt(0, 0.5f, settings, out o);
      Check(o.Intensity == 0.2f && o.Color.Equals(new Rgb8(255, 255, 255)), "enclosed cell");
      settings.Environs = 101;
      ThrowsAcLight(() => region.SkyAt(0, 0.5f, settings, out o), "changes sounds only",
                    "environs 101");

      using (var clock = new Clock(region)) {
        clock.Advance(0.0);
        CalendarTime cc = clock.Calendar;
        Check(cc.Year == 10 && cc.Day == 0 && cc.Hour == 7 && cc.DayGroup == 16,
              "Clock.Calendar at 0");
        Check(clock.SkyObjects.Length == 7, "Clock.SkyObjects");
        clock.SetEnclosedCell(true);
        Check(clock.ObjectAmbient.Intensity == 0.2f, "Clock.SetEnclosedCell(true)");
      }
    }
  }

  static int Main(string[] args) {
    var opt = new Dictionary<string, string>();
    for (int i = 0; i + 1 < args.Length; i += 2) opt[args[i]] = args[i + 1];
    foreach (string key in new[] { "--layout", "--lib-dir", "--version", "--scratch",
                                   "--static-lights" }) {
      if (!opt.ContainsKey(key)) {
        Console.Error.WriteLine(
            "usage: AcLightTest.exe --layout FILE --lib-dir DIR --version X.Y.Z --scratch DIR " +
            "--static-lights yes|no (missing " + key + ")");
        return 2;
      }
    }
    bool staticLights = opt["--static-lights"] == "yes";
    TestLayout(opt["--layout"], staticLights);
    TestLibrary(opt["--lib-dir"], opt["--version"]);
    TestSkyAndLight();
    TestErrors(opt["--scratch"]);
    TestClock();
    TestUbo();
    TestStaticLights(staticLights);
    TestCalendarAndSkyState();
    Console.WriteLine(passed_ + " passed, " + failed_ + " failed");
    return failed_ == 0 ? 0 : 1;
  }
}
