// AcLight: a C# wrapper (P/Invoke) over the aclight C API (include/aclight/aclight.h), the retail
// Asheron's Call sky, time of day and per-vertex lighting. One file, no unsafe code, C# 7 only, so
// that Mono's mcs and the .NET SDK both compile it. Usage, library lookup and the mapping of each
// type to its C counterpart: docs/c-api.md "C#".
//
// Rules the wrapper follows:
//  - every failed C call (ACLIGHT_ERROR) becomes an AcLightException whose Message is the text of
//    aclight_last_error(), read right after the call on the same thread;
//  - arguments the wrapper can check itself (null arrays, a normals array whose length is not a
//    multiple of 3, a too small output buffer) throw the usual ArgumentException family before any
//    C call; a Region or Clock used after Dispose throws ObjectDisposedException;
//  - the C objects live in SafeHandles, so a forgotten Dispose is freed by the finalizer and a
//    Dispose racing a call on another thread cannot free the object under it.
using System;
using System.Globalization;
using System.Runtime.InteropServices;
using System.Text;
using Microsoft.Win32.SafeHandles;

namespace AcLight {

  /// <summary>A failed aclight call; Message is aclight_last_error() of that call.</summary>
  public sealed class AcLightException : Exception {
    public AcLightException(string message) : base(message) {}
  }

  /// <summary>Three colour bytes (the C API's uint8_t[3]): raw, not pre-multiplied.</summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct Rgb8 : IEquatable<Rgb8> {
    public byte R, G, B;

    public Rgb8(byte r, byte g, byte b) {
      R = r;
      G = g;
      B = b;
    }

    public bool Equals(Rgb8 o) { return R == o.R && G == o.G && B == o.B; }
    public override bool Equals(object o) { return o is Rgb8 && Equals((Rgb8)o); }
    public override int GetHashCode() { return (R << 16) | (G << 8) | B; }
    public override string ToString() { return "(" + R + ", " + G + ", " + B + ")"; }
  }

  /// <summary>Three floats (the C API's float[3]); AC world axes: x east, y north, z up.</summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct Vec3 : IEquatable<Vec3> {
    public float X, Y, Z;

    public Vec3(float x, float y, float z) {
      X = x;
      Y = y;
      Z = z;
    }

    public bool Equals(Vec3 o) { return X.Equals(o.X) && Y.Equals(o.Y) && Z.Equals(o.Z); }
    public override bool Equals(object o) { return o is Vec3 && Equals((Vec3)o); }
    public override int GetHashCode() {
      return X.GetHashCode() ^ (Y.GetHashCode() << 1) ^ (Z.GetHashCode() << 2);
    }
    public override string ToString() {
      CultureInfo c = CultureInfo.InvariantCulture;
      return "(" + X.ToString("R", c) + ", " + Y.ToString("R", c) + ", " + Z.ToString("R", c) + ")";
    }
  }

  /// <summary>
  /// The lighting of one moment (aclight_lighting), field for field and at the same offsets
  /// (0, 4, 8, 20, 24, 28, 32, 36, 40, 44; 48 bytes): a plain value, copied on assignment.
  /// </summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct Lighting {
    /// <summary>Ambient brightness L (the 0.2 minimum applied).</summary>
    public float AmbientLevel;
    /// <summary>Ambient colour bytes, not pre-multiplied.</summary>
    public Rgb8 AmbientColor;
    /// <summary>Toward the light, |Sun| = directional brightness.</summary>
    public Vec3 Sun;
    /// <summary>Sun colour bytes, not pre-multiplied.</summary>
    public Rgb8 SunColor;
    /// <summary>World fog on: 1, off: 0 (an int, as in C).</summary>
    public int FogEnabled;
    /// <summary>Fog start and end distances, world units.</summary>
    public float FogMin, FogMax;
    public Rgb8 FogColor;
    /// <summary>The day group used.</summary>
    public int DayGroup;
    /// <summary>The day fraction used (0..1, 0.5 = noon).</summary>
    public float T;
  }

  /// <summary>The lighting formulas (aclight_model; docs/lighting.md).</summary>
  public enum Model { RetailTerrain, RetailObject, Seed, LegacyTerrain, LegacyMesh, LegacySky }

  /// <summary>Packing of the uniform block (aclight_ubo_layout; docs/gpu.md).</summary>
  public enum UboLayout { A = 0, B = 1 }

  /// <summary>Kind of a static light (aclight_static_light.type).</summary>
  public enum StaticLightType { Point = 0, Directional = 1, Spot = 2 }

  /// <summary>
  /// One static light of an interior cell (aclight_static_light): offsets 0, 4, 16, 28, 40, 44, 48;
  /// 52 bytes.
  /// </summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct StaticLight {
    public StaticLightType Type;
    /// <summary>Point light: position in the mesh's local frame.</summary>
    public Vec3 Position;
    /// <summary>Directional light: toward the light, local frame.</summary>
    public Vec3 Direction;
    /// <summary>Colour, 0..1 per channel.</summary>
    public Vec3 Color;
    public float Intensity, Falloff, ConeAngle;
  }

  /// <summary>
  /// The calendar at a server time (aclight_calendar): offsets 0, 8, 16, 20, 24, 28, 32, 36, 40;
  /// 48 bytes.
  /// </summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct CalendarTime {
    /// <summary>The game time evaluated (server seconds).</summary>
    public double Time;
    /// <summary>Server seconds at which the current day began.</summary>
    public double TimeOfDayBegin;
    public int Year;
    /// <summary>0-based day of the year.</summary>
    public int Day;
    /// <summary>Index of the season (Region.SeasonName).</summary>
    public int Season;
    /// <summary>Index of the hour (Region.HourName).</summary>
    public int Hour;
    /// <summary>1 for a night hour, else 0 (an int, as in C).</summary>
    public int IsNight;
    /// <summary>The day group of that day; -1 without day groups.</summary>
    public int DayGroup;
    /// <summary>The day fraction.</summary>
    public float T;
  }

  /// <summary>
  /// A sky object's state at a moment (aclight_sky_object, SkyDesc::GetSky): offsets 0, 4, 8, 12,
  /// 16, 20, 24, 28, 32, 36; 40 bytes.
  /// </summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct SkyObject {
    /// <summary>0: not visible at this moment.</summary>
    public uint GfxId;
    public uint PesId;
    /// <summary>Degrees.</summary>
    public float Heading;
    /// <summary>Degrees along the arc.</summary>
    public float Rotation;
    public float TexVelocityX, TexVelocityY;
    /// <summary>Percentages; -1 where no keyframe replace sets them.</summary>
    public float Transparent, Luminosity, MaxBright;
    public uint Properties;
  }

  /// <summary>The ambient objects are lit with (aclight_object_ambient): 8 bytes.</summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct ObjectAmbient {
    public float Intensity;
    public Rgb8 Color;
  }

  /// <summary>
  /// The player's and the server's settings in their settled state (aclight_sky_settings): ints as
  /// in C; a default value is retail's default. 12 bytes.
  /// </summary>
  [StructLayout(LayoutKind.Sequential)]
  public struct SkySettings {
    /// <summary>The server's environs option, fully blended (1-6, 9999; 0 none).</summary>
    public int Environs;
    /// <summary>Non-zero: LScape::SetDay, lighting from t = 0.5.</summary>
    public int AlwaysDaylight;
    /// <summary>Non-zero: the viewer in an enclosed cell (object ambient 0.2 white).</summary>
    public int EnclosedCell;
  }

  /// <summary>The library itself.</summary>
  public static class Library {
    /// <summary>"major.minor.patch" of the loaded libaclight.</summary>
    public static string Version {
      get { return Native.Utf8ToString(Native.aclight_version()); }
    }

    /// <summary>major·10000 + minor·100 + patch of the loaded libaclight.</summary>
    public static uint VersionNumber {
      get { return Native.aclight_version_number(); }
    }

    /// <summary>Model from its name: "retail-terrain", "retail-object", "seed", "legacy-terrain",
    /// "legacy-mesh", "legacy-sky".</summary>
    public static Model ModelFromName(string name) {
      if (name == null)
        throw new ArgumentNullException("name");
      Model m;
      Native.Check(Native.aclight_model_from_name(Native.ToUtf8(name), out m));
      return m;
    }
  }

  /// <summary>A region (aclight_region): its sky, calendar and fog. Read-only once open, so it may
  /// be shared between threads.</summary>
  public sealed class Region : IDisposable {
    readonly Native.RegionHandle handle_;

    Region(Native.RegionHandle handle) { handle_ = handle; }

    /// <summary>Opens a client_portal.dat path, a region JSON path, or "builtin".</summary>
    public static Region Open(string pathOrBuiltin) {
      if (pathOrBuiltin == null)
        throw new ArgumentNullException("pathOrBuiltin");
      IntPtr p;
      Native.Check(Native.aclight_region_open(Native.ToUtf8(pathOrBuiltin), out p));
      return new Region(new Native.RegionHandle(p));
    }

    /// <summary>Number of day groups of the region's sky (0 if it has none).</summary>
    public int DayGroupCount {
      get { return Native.aclight_region_day_group_count(Handle); }
    }

    /// <summary>The lighting at day fraction t of day group dayGroup (-1: the group of day 0 of
    /// the region's zero year).</summary>
    public Lighting SkyAt(int dayGroup, float t) {
      Lighting l;
      Native.Check(Native.aclight_sky_at(Handle, dayGroup, t, out l));
      return l;
    }

    /// <summary>The lighting at server time serverSeconds, through the region's calendar.</summary>
    public Lighting SkyAtTime(double serverSeconds) {
      Lighting l;
      Native.Check(Native.aclight_sky_at_time(Handle, serverSeconds, out l));
      return l;
    }

    /// <summary>The lighting at day fraction t of dayGroup under settings; objectAmbient receives
    /// the object ambient.</summary>
    public Lighting SkyAt(int dayGroup, float t, SkySettings settings,
                          out ObjectAmbient objectAmbient) {
      Lighting l;
      Native.Check(Native.aclight_sky_at_settings(Handle, dayGroup, t, ref settings, out l,
                                                  out objectAmbient));
      return l;
    }

    /// <summary>The calendar at server time serverSeconds.</summary>
    public CalendarTime CalendarAt(double serverSeconds) {
      CalendarTime c;
      Native.Check(Native.aclight_calendar_at(Handle, serverSeconds, out c));
      return c;
    }

    /// <summary>The retail date string at serverSeconds ("Leafdawning 11, 15 P.Y.").</summary>
    public string DateString(double serverSeconds) {
      Native.RegionHandle h = Handle;
      return Native.ReadString(
          (byte[] buf, UIntPtr cap, out UIntPtr len) =>
              Native.aclight_calendar_date_string(h, serverSeconds, buf, cap, out len));
    }

    /// <summary>The name of hour `hour` (CalendarTime.Hour).</summary>
    public string HourName(int hour) {
      Native.RegionHandle h = Handle;
      return Native.ReadString((byte[] buf, UIntPtr cap, out UIntPtr len) =>
                                   Native.aclight_calendar_hour_name(h, hour, buf, cap, out len));
    }

    /// <summary>The name of season `season` (CalendarTime.Season).</summary>
    public string SeasonName(int season) {
      Native.RegionHandle h = Handle;
      return Native.ReadString(
          (byte[] buf, UIntPtr cap, out UIntPtr len) =>
              Native.aclight_calendar_season_name(h, season, buf, cap, out len));
    }

    /// <summary>The sun's lerped heading (compass degrees) and pitch (degrees above the horizon) at
    /// day fraction t of dayGroup (-1 as in SkyAt).</summary>
    public void SunAngles(int dayGroup, float t, out double heading, out double pitch) {
      Native.Check(Native.aclight_sun_angles(Handle, dayGroup, t, out heading, out pitch));
    }

    /// <summary>The sky objects of dayGroup at day fraction t, in the group's order.</summary>
    public SkyObject[] SkyObjects(int dayGroup, float t) {
      Native.RegionHandle h = Handle;
      return Native.ReadSkyObjects((SkyObject[] o, UIntPtr cap, out UIntPtr n) =>
                                       Native.aclight_sky_objects(h, dayGroup, t, o, cap, out n));
    }

    public void Dispose() { handle_.Dispose(); }

    internal Native.RegionHandle Handle {
      get {
        if (handle_.IsClosed)
          throw new ObjectDisposedException("AcLight.Region");
        return handle_;
      }
    }
  }

  /// <summary>The frame-loop clock (aclight_clock, retail's 3 s tick and 20 s light tick). Holds a
  /// copy of its region. Advance and the setters mutate it: one thread at a time.</summary>
  public sealed class Clock : IDisposable {
    readonly Native.ClockHandle handle_;

    /// <summary>A clock over a copy of region (the region may be disposed afterwards).</summary>
    public Clock(Region region) {
      if (region == null)
        throw new ArgumentNullException("region");
      IntPtr p;
      Native.Check(Native.aclight_clock_create(region.Handle, out p));
      handle_ = new Native.ClockHandle(p);
    }

    /// <summary>One frame at server time now (seconds, non-decreasing). True when a light tick ran,
    /// so vertex colours must be recomputed from Lighting.</summary>
    public bool Advance(double now) {
      int relit;
      Native.Check(Native.aclight_clock_advance(Handle, now, out relit));
      return relit != 0;
    }

    /// <summary>The lighting of the last relight.</summary>
    public Lighting Lighting {
      get {
        Lighting l;
        Native.Check(Native.aclight_clock_lighting(Handle, out l));
        return l;
      }
    }

    /// <summary>LScape::SetDay: lighting pinned to noon (T = 0.5) while on; relights on the next
    /// Advance.</summary>
    public void SetAlwaysDaylight(bool on) {
      Native.Check(Native.aclight_clock_set_always_daylight(Handle, on ? 1 : 0));
    }

    /// <summary>The server's "environs" option (0 = off). True when it changes lighting or fog.
    /// </summary>
    public bool SetEnvirons(int option) {
      int applied;
      Native.Check(Native.aclight_clock_set_environs(Handle, option, out applied));
      return applied != 0;
    }

    /// <summary>The clock's calendar after its last Advance.</summary>
    public CalendarTime Calendar {
      get {
        CalendarTime c;
        Native.Check(Native.aclight_clock_calendar(Handle, out c));
        return c;
      }
    }

    /// <summary>The sky objects of the clock's last frame.</summary>
    public SkyObject[] SkyObjects {
      get {
        Native.ClockHandle h = Handle;
        return Native.ReadSkyObjects((SkyObject[] o, UIntPtr cap, out UIntPtr n) =>
                                         Native.aclight_clock_sky_objects(h, o, cap, out n));
      }
    }

    /// <summary>CellManager::ChangePosition: true sets the object ambient to 0.2 white (an
    /// enclosed cell), false back to the landscape's; the next relight sets the landscape's.
    /// </summary>
    public void SetEnclosedCell(bool enclosed) {
      Native.Check(Native.aclight_clock_set_enclosed_cell(Handle, enclosed ? 1 : 0));
    }

    /// <summary>The clock's object ambient now.</summary>
    public ObjectAmbient ObjectAmbient {
      get {
        ObjectAmbient o;
        Native.Check(Native.aclight_clock_object_ambient(Handle, out o));
        return o;
      }
    }

    public void Dispose() { handle_.Dispose(); }

    Native.ClockHandle Handle {
      get {
        if (handle_.IsClosed)
          throw new ObjectDisposedException("AcLight.Clock");
        return handle_;
      }
    }
  }

  /// <summary>Per-vertex colours (aclight_light_vertices, bit-identical to the C++ kernels).
  /// Normals: x y z per vertex, unit length, AC world axes.</summary>
  public static class Vertices {
    /// <summary>Float RGB per vertex: 3 floats per vertex.</summary>
    public static float[] Light(Lighting lighting, Model model, float[] normalsXyz) {
      var rgb = new float[Native.Elements(Native.VertexCount(normalsXyz, "normalsXyz"), 3)];
      Light(lighting, model, normalsXyz, rgb);
      return rgb;
    }

    /// <summary>Into a caller's buffer of at least 3 floats per vertex (no allocation).</summary>
    public static void Light(Lighting lighting, Model model, float[] normalsXyz, float[] rgbOut) {
      int n = Native.VertexCount(normalsXyz, "normalsXyz");
      Native.CheckOutput(rgbOut, Native.Elements(n, 3), "rgbOut");
      Native.Check(
          Native.aclight_light_vertices(ref lighting, model, normalsXyz, (UIntPtr)(uint)n, rgbOut));
    }

    /// <summary>Bytes r g b a per vertex (a = 255), truncated as retail's vertex diffuse.</summary>
    public static byte[] LightRgba8(Lighting lighting, Model model, float[] normalsXyz) {
      var rgba = new byte[Native.Elements(Native.VertexCount(normalsXyz, "normalsXyz"), 4)];
      LightRgba8(lighting, model, normalsXyz, rgba);
      return rgba;
    }

    /// <summary>Into a caller's buffer of at least 4 bytes per vertex (no allocation).</summary>
    public static void LightRgba8(Lighting lighting, Model model, float[] normalsXyz,
                                  byte[] rgbaOut) {
      int n = Native.VertexCount(normalsXyz, "normalsXyz");
      Native.CheckOutput(rgbaOut, Native.Elements(n, 4), "rgbaOut");
      Native.Check(Native.aclight_light_vertices_rgba8(ref lighting, model, normalsXyz,
                                                       (UIntPtr)(uint)n, rgbaOut));
    }
  }

  /// <summary>The std140 SceneLightingUbo uniform block (docs/gpu.md), ready for glBufferSubData.
  /// </summary>
  public static class Ubo {
    /// <summary>Size of the block in bytes.</summary>
    public static int Size {
      get { return checked((int)Native.aclight_ubo_size().ToUInt64()); }
    }

    public static byte[] Bytes(Lighting lighting, Model model, UboLayout layout) {
      var bytes = new byte[Size];
      Write(lighting, model, layout, bytes);
      return bytes;
    }

    /// <summary>Into a caller's buffer (the C call rejects one shorter than Size).</summary>
    public static void Write(Lighting lighting, Model model, UboLayout layout, byte[] output) {
      if (output == null)
        throw new ArgumentNullException("output");
      Native.Check(Native.aclight_ubo_bytes(ref lighting, model, layout, output,
                                            (UIntPtr)(uint)output.Length));
    }
  }

  /// <summary>Static lights baked into an interior mesh's vertex colours
  /// (aclight_bake_static_lights; docs/c-api.md). Needs a libaclight that has the entry point: an
  /// older one makes Bake throw AcLightException.</summary>
  public static class StaticLights {
    /// <summary>Bytes r g b 255 per vertex. positionsXyz and normalsXyz: 3 floats per vertex, in
    /// the mesh's local frame.</summary>
    public static byte[] Bake(float[] positionsXyz, float[] normalsXyz, StaticLight[] lights) {
      var rgba = new byte[Native.Elements(Native.VertexCount(positionsXyz, "positionsXyz"), 4)];
      Bake(positionsXyz, normalsXyz, lights, rgba);
      return rgba;
    }

    /// <summary>Into a caller's buffer of at least 4 bytes per vertex.</summary>
    public static void Bake(float[] positionsXyz, float[] normalsXyz, StaticLight[] lights,
                            byte[] rgbaOut) {
      int n = Native.VertexCount(positionsXyz, "positionsXyz");
      if (Native.VertexCount(normalsXyz, "normalsXyz") != n) {
        throw new ArgumentException("normalsXyz must hold as many vertices as positionsXyz",
                                    "normalsXyz");
      }
      if (lights == null)
        throw new ArgumentNullException("lights");
      Native.CheckOutput(rgbaOut, Native.Elements(n, 4), "rgbaOut");
      int status;
      try {
        status = Native.aclight_bake_static_lights(positionsXyz, normalsXyz, (UIntPtr)(uint)n,
                                                   lights, (UIntPtr)(uint)lights.Length, rgbaOut);
      } catch (EntryPointNotFoundException) {
        throw new AcLightException("aclight_bake_static_lights: not in this libaclight (" +
                                   Library.Version + ")");
      }
      Native.Check(status);
    }
  }

  /// <summary>The C entry points, as declared in aclight.h. Not for users: the classes above wrap
  /// them.</summary>
  internal static class Native {
    // DllImport("aclight"): Mono and .NET look for libaclight.so (aclight.dll, libaclight.dylib);
    // docs/c-api.md "Finding libaclight".
    const string Lib = "aclight";
    const int Ok = 0;

    internal sealed class RegionHandle : SafeHandleZeroOrMinusOneIsInvalid {
      internal RegionHandle(IntPtr p) : base(true) { SetHandle(p); }
      protected override bool ReleaseHandle() {
        aclight_region_close(handle);
        return true;
      }
    }

    internal sealed class ClockHandle : SafeHandleZeroOrMinusOneIsInvalid {
      internal ClockHandle(IntPtr p) : base(true) { SetHandle(p); }
      protected override bool ReleaseHandle() {
        aclight_clock_destroy(handle);
        return true;
      }
    }

    // Strings cross as NUL-terminated UTF-8 bytes, whatever the runtime's default string
    // marshalling (ANSI on Windows .NET, UTF-8 elsewhere).
    internal static byte[] ToUtf8(string s) {
      var bytes = new byte[Encoding.UTF8.GetByteCount(s) + 1];
      Encoding.UTF8.GetBytes(s, 0, s.Length, bytes, 0);
      return bytes;
    }

    internal static string Utf8ToString(IntPtr p) {
      if (p == IntPtr.Zero)
        return "";
      int n = 0;
      while (Marshal.ReadByte(p, n) != 0) ++n;
      var bytes = new byte[n];
      Marshal.Copy(p, bytes, 0, n);
      return Encoding.UTF8.GetString(bytes);
    }

    // Read aclight_last_error() before anything else calls into aclight on this thread.
    internal static void Check(int status) {
      if (status != Ok)
        throw new AcLightException(Utf8ToString(aclight_last_error()));
    }

    internal static int VertexCount(float[] xyz, string name) {
      if (xyz == null)
        throw new ArgumentNullException(name);
      if (xyz.Length % 3 != 0) {
        throw new ArgumentException(
            name + " must hold 3 floats per vertex (length " + xyz.Length + ")", name);
      }
      return xyz.Length / 3;
    }

    internal static int Elements(int vertices, int perVertex) {
      long n = (long)vertices * perVertex;
      if (n > int.MaxValue)
        throw new ArgumentOutOfRangeException("vertices", "too many vertices for one array");
      return (int)n;
    }

    internal static void CheckOutput(Array output, int needed, string name) {
      if (output == null)
        throw new ArgumentNullException(name);
      if (output.Length < needed) {
        throw new ArgumentException(
            name + " holds " + output.Length + " elements, " + needed + " needed", name);
      }
    }

    // The two-call pattern of the C API's caller buffers (docs/c-api.md "Rules"): the size first,
    // then the buffer.
    internal delegate int StringCall(byte[] buf, UIntPtr capacity, out UIntPtr length);
    internal delegate int ArrayCall(SkyObject[] output, UIntPtr capacity, out UIntPtr count);

    internal static string ReadString(StringCall call) {
      UIntPtr length;
      Check(call(null, UIntPtr.Zero, out length));
      var buf = new byte[(int)length.ToUInt64() + 1];
      Check(call(buf, (UIntPtr)buf.Length, out length));
      return Encoding.UTF8.GetString(buf, 0, (int)length.ToUInt64());
    }

    internal static SkyObject[] ReadSkyObjects(ArrayCall call) {
      UIntPtr count;
      Check(call(null, UIntPtr.Zero, out count));
      var objects = new SkyObject[(int)count.ToUInt64()];
      if (objects.Length > 0)
        Check(call(objects, (UIntPtr)objects.Length, out count));
      return objects;
    }

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern IntPtr aclight_version();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern uint aclight_version_number();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern IntPtr aclight_last_error();

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_region_open([In] byte[] pathOrBuiltin, out IntPtr region);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern void aclight_region_close(IntPtr region);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_region_day_group_count(RegionHandle region);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_sky_at(RegionHandle region, int dayGroup, float t,
                                              out Lighting l);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_sky_at_time(RegionHandle region, double serverSeconds,
                                                   out Lighting l);

    // const aclight_lighting* as `ref` (a pointer to the caller's copy); `in` would be marshalled
    // by value by mcs.
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_light_vertices(ref Lighting l, Model model,
                                                      [In] float[] normalsXyz, UIntPtr count,
                                                      [Out] float[] rgbOut);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_light_vertices_rgba8(ref Lighting l, Model model,
                                                            [In] float[] normalsXyz, UIntPtr count,
                                                            [Out] byte[] rgbaOut);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_model_from_name([In] byte[] name, out Model model);

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_create(RegionHandle region, out IntPtr clock);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern void aclight_clock_destroy(IntPtr clock);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_advance(ClockHandle clock, double now, out int relit);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_lighting(ClockHandle clock, out Lighting l);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_set_always_daylight(ClockHandle clock, int on);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_set_environs(ClockHandle clock, int option,
                                                          out int applied);

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_calendar_at(RegionHandle region, double serverSeconds,
                                                   out CalendarTime c);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_calendar_date_string(RegionHandle region,
                                                            double serverSeconds, [Out] byte[] buf,
                                                            UIntPtr capacity, out UIntPtr length);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_calendar_hour_name(RegionHandle region, int hour,
                                                          [Out] byte[] buf, UIntPtr capacity,
                                                          out UIntPtr length);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_calendar_season_name(RegionHandle region, int season,
                                                            [Out] byte[] buf, UIntPtr capacity,
                                                            out UIntPtr length);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_sun_angles(RegionHandle region, int dayGroup, float t,
                                                  out double heading, out double pitch);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_sky_objects(RegionHandle region, int dayGroup, float t,
                                                   [Out] SkyObject[] output, UIntPtr capacity,
                                                   out UIntPtr count);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_sky_at_settings(RegionHandle region, int dayGroup, float t,
                                                       ref SkySettings settings, out Lighting l,
                                                       out ObjectAmbient objectAmbient);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_calendar(ClockHandle clock, out CalendarTime c);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_sky_objects(ClockHandle clock,
                                                         [Out] SkyObject[] output, UIntPtr capacity,
                                                         out UIntPtr count);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_set_enclosed_cell(ClockHandle clock, int enclosed);
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_clock_object_ambient(ClockHandle clock,
                                                            out ObjectAmbient objectAmbient);

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern UIntPtr aclight_ubo_size();
    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_ubo_bytes(ref Lighting l, Model model, UboLayout layout,
                                                 [Out] byte[] output, UIntPtr capacity);

    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl, ExactSpelling = true)]
    internal static extern int aclight_bake_static_lights([In] float[] positions,
                                                          [In] float[] normals, UIntPtr vertexCount,
                                                          [In] StaticLight[] lights,
                                                          UIntPtr lightCount, [Out] byte[] outRgba);
  }

}  // namespace AcLight
