#!/usr/bin/env python3
"""Writes data/builtin_region.json, the embedded `builtin` region (docs/sky.md "The builtin region").

Measured data (Dereth's published region values, listed in docs/sky.md "The builtin region", and the
end-of-retail values of issue 11):
  - the Dereth calendar (GameTime::UnPack, docs/dat.md "Records");
  - Dereth's 20 day groups in its order and with its names: Sunny x3, Rainy, Sunny x3,
    Rainy, Clear, Rainy, Clear, Clear, Cloudy x3, Rainy x5, chance_of_occur 5.0 each, with
    Dereth's keyframe counts (Sunny, Clear, Cloudy 11; Rainy 13, the last two Rainy 11);
  - tick_size 0.8 and light_tick_size 15 (the end-of-retail values);
  - group 0 "Sunny": its 11 keyframes with headings/pitches derived from the published sun
    vectors (night pitch taken as 0.9 degrees), and its sky objects;
  - group 8 "Clear", keyframe 4: begins at 0.27 with world fog 150..2400, colour 0xFFC3C8DC.
Choices where the published data is silent (documented in docs/sky.md):
  - world_fog = 1 and alpha 0xFF on every colour; no SkyObjectReplace lists in "Sunny";
  - the land_height_table is the SAMPLE 2*i (the real table is unpublished).
SAMPLE data designed for aclight (not from any dat): every other keyframe value of every group
other than 0 (groups 1, 2, 4, 5, 6 repeat group 0's keys; the Clear, Cloudy and Rainy groups
carry sample skies). Each group says what in it is sample in its "aclight_sample" field, which
the reader ignores.
"""
import json
import os



def argb(r, g, b, a=0xFF):
    return "0x%02X%02X%02X%02X" % (a, r, g, b)


def key(begin, dir_bright, dir_rgb, amb_bright, amb_rgb, fog_rgb, fmin, fmax, heading, pitch,
        replaces=()):
    return {
        "begin": begin, "dir_bright": dir_bright, "dir_heading": heading, "dir_pitch": pitch,
        "dir_color": argb(*dir_rgb), "amb_bright": amb_bright, "amb_color": argb(*amb_rgb),
        "min_world_fog": fmin, "max_world_fog": fmax, "world_fog_color": argb(*fog_rgb),
        "world_fog": 1, "sky_obj_replace": list(replaces),
    }


def obj(gfx, begin, end, a0, a1, vx=0.0, vy=0.0, props=0):
    return {"begin_time": begin, "end_time": end, "begin_angle": a0, "end_angle": a1,
            "tex_velocity_x": vx, "tex_velocity_y": vy, "default_gfx_object_id": gfx,
            "default_pes_object_id": 0, "properties": props}


def rep(index, transparent=-1.0, luminosity=0.0, max_bright=0.0, gfx=0, rotate=0.0):
    return {"object_index": index, "gfx_obj_id": gfx, "rotate": rotate,
            "transparent": transparent, "luminosity": luminosity, "max_bright": max_bright}


NIGHT_PITCH = 0.9  # derived from the published night sun vector: (90|270, 0.90 ± 0.005); unconfirmed from the dat

# Dereth's Sunny keyframes (docs/sky.md "The builtin region"), in file order. (begin, dir_bright, dir RGB, amb_bright, amb RGB, fog RGB,
# min fog, max fog, heading, pitch)
SUNNY = [
    (0.0, 0.25, (220, 220, 220), 0.40, (200, 100, 255), (23, 23, 40), 0.0, 400.0, 90.0, NIGHT_PITCH),
    (0.02, 0.25, (220, 220, 220), 0.45, (200, 100, 255), (23, 23, 35), 0.0, 400.0, 90.0, NIGHT_PITCH),
    (0.16, 0.40, (220, 220, 220), 0.45, (200, 180, 255), (23, 23, 40), 0.0, 400.0, 90.0, NIGHT_PITCH),
    (0.21, 0.50, (250, 215, 151), 0.40, (190, 190, 255), (60, 60, 80), 90.0, 800.0, 90.0, 10.0),
    (0.27, 0.70, (250, 215, 151), 0.35, (230, 230, 255), (195, 200, 220), 150.0, 2400.0, 90.0, 20.0),
    (0.61, 0.80, (250, 215, 151), 0.35, (230, 230, 255), (195, 200, 220), 150.0, 2400.0, 90.0, 90.0),
    (0.611, 0.80, (250, 215, 151), 0.35, (230, 230, 255), (195, 200, 220), 150.0, 2400.0, 270.0, 90.0),
    (0.84, 0.75, (250, 215, 151), 0.35, (200, 200, 255), (200, 200, 200), 150.0, 2400.0, 270.0, 20.0),
    (0.9, 0.50, (255, 255, 150), 0.40, (200, 180, 255), (90, 60, 60), 90.0, 800.0, 270.0, 10.0),
    (0.96, 0.35, (220, 220, 220), 0.40, (200, 100, 255), (23, 23, 35), 0.0, 400.0, 270.0, NIGHT_PITCH),
    (0.999, 0.25, (220, 220, 220), 0.40, (200, 100, 255), (23, 23, 35), 0.0, 400.0, 270.0, NIGHT_PITCH),
]

# Dereth's sky objects (docs/sky.md "The builtin region"; 0x01001348 is the sun). Index order is our choice.
SKY_OBJECTS = [
    obj(0x01001348, 0.16, 0.94, -23.0, 203.0),   # 0 sun (day body, t 0.16..0.94)
    obj(0x01001F67, 0.04, 0.21, -20.0, 190.0),   # 1 amber moon
    obj(0x01001F6A, 0.0, 0.23, -20.0, 190.0),    # 2 green moon
    obj(0x010015EE, 0.0, 0.0, 0.0, 0.0),         # 3 base shell (always visible)
    obj(0x010015EF, 0.0, 0.0, 0.0, 0.0),         # 4 base shell
    obj(0x01004C36, 0.0, 0.0, 0.0, 0.0, -0.013, 0.013),  # 5 cloud band, group 0's scroll
    obj(0x02000714, 0.0, 0.0, 0.0, 0.0),         # 6 Setup
]
CLOUDS = 5


def sunny():
    return {"chance_of_occur": 5.0, "name": "Sunny", "sky_objects": SKY_OBJECTS,
            "sky_times": [key(*k) for k in SUNNY]}


def clear():
    # SAMPLE: a cloudless day: crisper, bluer, farther fog; the cloud band fully transparent.
    # REAL (group 8): keyframe 4 begins at 0.27 with fog 150..2400, colour 0xFFC3C8DC; the other
    # values of that keyframe and all of the others are sample.
    hide = [rep(CLOUDS, transparent=100.0)]
    k = [
        (0.0, 0.20, (200, 210, 235), 0.35, (120, 110, 230), (10, 12, 30), 0.0, 500.0, 90.0, NIGHT_PITCH),
        (0.02, 0.22, (200, 210, 235), 0.38, (130, 120, 232), (12, 14, 34), 0.0, 500.0, 90.0, NIGHT_PITCH),
        (0.16, 0.35, (210, 215, 235), 0.40, (170, 170, 240), (20, 24, 48), 0.0, 600.0, 90.0, NIGHT_PITCH),
        (0.21, 0.55, (255, 200, 140), 0.40, (200, 190, 240), (120, 110, 130), 100.0, 1200.0, 90.0, 8.0),
        (0.27, 0.80, (255, 235, 200), 0.35, (215, 225, 255), (195, 200, 220), 150.0, 2400.0, 90.0, 25.0),
        (0.61, 1.00, (255, 250, 235), 0.35, (220, 232, 255), (165, 200, 245), 250.0, 3600.0, 90.0, 88.0),
        (0.611, 1.00, (255, 250, 235), 0.35, (220, 232, 255), (165, 200, 245), 250.0, 3600.0, 270.0, 88.0),
        (0.80, 0.85, (255, 235, 200), 0.35, (215, 225, 255), (170, 200, 240), 200.0, 3200.0, 270.0, 30.0),
        (0.88, 0.55, (255, 170, 110), 0.40, (210, 170, 220), (170, 110, 100), 100.0, 1200.0, 270.0, 8.0),
        (0.94, 0.30, (210, 215, 235), 0.38, (150, 130, 235), (30, 28, 52), 0.0, 600.0, 270.0, NIGHT_PITCH),
        (0.999, 0.20, (200, 210, 235), 0.35, (120, 110, 230), (10, 12, 30), 0.0, 500.0, 270.0, NIGHT_PITCH),
    ]
    return {"chance_of_occur": 5.0, "name": "Clear", "sky_objects": SKY_OBJECTS,
            "sky_times": [key(*x, replaces=hide) for x in k]}


def cloudy():
    # SAMPLE: an overcast day: weak grey sun, more ambient, grey haze, nearer fog; the sun disc
    # half hidden (transparent 60) through the day keys, the clouds scrolling the other way.
    objs = [dict(o) for o in SKY_OBJECTS]
    objs[CLOUDS] = obj(0x01004C36, 0.0, 0.0, 0.0, 0.0, 0.005, -0.0073)
    veil = [rep(0, transparent=60.0)]
    k = [
        (0.0, 0.15, (170, 170, 185), 0.40, (120, 115, 160), (28, 28, 34), 0.0, 350.0, 90.0, NIGHT_PITCH, ()),
        (0.16, 0.25, (180, 180, 190), 0.45, (150, 150, 175), (40, 40, 46), 0.0, 350.0, 90.0, NIGHT_PITCH, ()),
        (0.21, 0.35, (200, 195, 185), 0.45, (165, 165, 180), (85, 85, 92), 60.0, 700.0, 90.0, 10.0, veil),
        (0.27, 0.45, (215, 210, 200), 0.50, (185, 185, 195), (150, 152, 158), 100.0, 1600.0, 90.0, 25.0, veil),
        (0.45, 0.50, (220, 218, 210), 0.55, (195, 195, 205), (160, 162, 168), 120.0, 1800.0, 90.0, 65.0, veil),
        (0.61, 0.50, (220, 218, 210), 0.55, (195, 195, 205), (160, 162, 168), 120.0, 1800.0, 90.0, 88.0, veil),
        (0.611, 0.50, (220, 218, 210), 0.55, (195, 195, 205), (160, 162, 168), 120.0, 1800.0, 270.0, 88.0, veil),
        (0.80, 0.45, (215, 210, 200), 0.50, (185, 185, 195), (150, 152, 158), 100.0, 1600.0, 270.0, 30.0, veil),
        (0.88, 0.35, (205, 190, 175), 0.45, (170, 160, 175), (95, 88, 90), 60.0, 700.0, 270.0, 10.0, veil),
        (0.94, 0.22, (180, 180, 190), 0.42, (135, 130, 165), (40, 40, 46), 0.0, 350.0, 270.0, NIGHT_PITCH, ()),
        (0.999, 0.15, (170, 170, 185), 0.40, (120, 115, 160), (28, 28, 34), 0.0, 350.0, 270.0, NIGHT_PITCH, ()),
    ]
    return {"chance_of_occur": 5.0, "name": "Cloudy", "sky_objects": objs,
            "sky_times": [key(*x[:10], replaces=x[10]) for x in k]}


def rainy(keys=13):
    # SAMPLE: rain: a dim blue-grey day with close fog, 13 keys like Dereth's rainy groups; the sun
    # and moons hidden (transparent 100), the clouds darkened (max_bright 40..60, lerped between keys).
    objs = [dict(o) for o in SKY_OBJECTS]
    objs[CLOUDS] = obj(0x01004C36, 0.0, 0.0, 0.0, 0.0, 0.005, -0.0073)

    def rp(bright):
        return [rep(0, transparent=100.0), rep(1, transparent=100.0), rep(2, transparent=100.0),
                rep(CLOUDS, max_bright=bright)]
    k = [
        (0.0, 0.10, (150, 155, 175), 0.38, (90, 95, 140), (18, 20, 26), 0.0, 250.0, 90.0, NIGHT_PITCH, 40.0),
        (0.08, 0.10, (150, 155, 175), 0.40, (95, 100, 145), (20, 22, 28), 0.0, 250.0, 90.0, NIGHT_PITCH, 40.0),
        (0.16, 0.15, (160, 165, 180), 0.42, (120, 125, 155), (30, 33, 40), 0.0, 300.0, 90.0, NIGHT_PITCH, 45.0),
        (0.21, 0.20, (170, 175, 185), 0.45, (140, 145, 165), (60, 64, 72), 40.0, 500.0, 90.0, 10.0, 50.0),
        (0.27, 0.25, (180, 185, 195), 0.48, (155, 160, 178), (100, 106, 115), 60.0, 900.0, 90.0, 25.0, 55.0),
        (0.40, 0.28, (185, 190, 200), 0.50, (160, 166, 182), (110, 116, 125), 60.0, 900.0, 90.0, 55.0, 60.0),
        (0.61, 0.28, (185, 190, 200), 0.50, (160, 166, 182), (110, 116, 125), 60.0, 900.0, 90.0, 88.0, 60.0),
        (0.611, 0.28, (185, 190, 200), 0.50, (160, 166, 182), (110, 116, 125), 60.0, 900.0, 270.0, 88.0, 60.0),
        (0.75, 0.25, (180, 185, 195), 0.48, (155, 160, 178), (100, 106, 115), 60.0, 900.0, 270.0, 45.0, 55.0),
        (0.84, 0.22, (175, 175, 185), 0.46, (145, 145, 168), (80, 82, 92), 50.0, 700.0, 270.0, 20.0, 50.0),
        (0.90, 0.18, (170, 160, 170), 0.44, (130, 125, 155), (50, 48, 56), 40.0, 500.0, 270.0, 10.0, 45.0),
        (0.96, 0.12, (155, 158, 175), 0.40, (100, 102, 145), (24, 25, 32), 0.0, 300.0, 270.0, NIGHT_PITCH, 40.0),
        (0.999, 0.10, (150, 155, 175), 0.38, (90, 95, 140), (18, 20, 26), 0.0, 250.0, 270.0, NIGHT_PITCH, 40.0),
    ]
    if keys == 11:  # Dereth's last two Rainy groups have 11 keyframes: drop 0.08 and 0.40
        k = [x for x in k if x[0] not in (0.08, 0.40)]
    return {"chance_of_occur": 5.0, "name": "Rainy", "sky_objects": objs,
            "sky_times": [key(*x[:10], replaces=rp(x[10])) for x in k]}


SAMPLE_NOTE = {
    "Sunny": "SAMPLE: the keyframes and sky objects of group 0 (Dereth's own for this group are "
             "unpublished)",
    "Clear": "SAMPLE: every value except, in group 8, keyframe 4's begin 0.27 and world fog "
             "150..2400, 0xFFC3C8DC (end-of-retail data)",
    "Cloudy": "SAMPLE: every keyframe value",
    "Rainy": "SAMPLE: every keyframe value",
}


def labelled(group, note):
    g = dict(group)
    g["aclight_sample"] = note
    return g


def dereth_day_groups():
    # Dereth's order, names and keyframe counts (docs/sky.md "The builtin region").
    order = ["Sunny"] * 3 + ["Rainy"] + ["Sunny"] * 3 + ["Rainy", "Clear", "Rainy", "Clear",
             "Clear"] + ["Cloudy"] * 3 + ["Rainy"] * 5
    make = {"Sunny": sunny, "Clear": clear, "Cloudy": cloudy, "Rainy": rainy}
    groups = []
    for i, name in enumerate(order):
        if i == 0:
            groups.append(labelled(sunny(), "REAL: Dereth's group 0 (keyframes and sky objects, docs/sky.md); "
                                   "world_fog flags, alpha bytes and the night pitch chosen"))
        elif name == "Rainy" and i >= 18:
            groups.append(labelled(rainy(keys=11), SAMPLE_NOTE[name]))
        else:
            groups.append(labelled(make[name](), SAMPLE_NOTE[name]))
    return groups


HOURS = ["Darktide", "Darktide-and-Half", "Foredawn", "Foredawn-and-Half", "Dawnsong",
         "Dawnsong-and-Half", "Morntide", "Morntide-and-Half", "Midsong", "Midsong-and-Half",
         "Warmtide", "Warmtide-and-Half", "Evensong", "Evensong-and-Half", "Gloaming",
         "Gloaming-and-Half"]
SEASONS = ["Morningthaw", "Solclaim", "Seedsow", "Leafdawning", "Verdantine", "Thistledown",
           "HarvestGain", "Leafcull", "Frostfell", "Snowreap", "Coldeve", "Wintersebb"]

# SAMPLE terrain texturing (docs/terrain-texture.md "The builtin region's terrain"): Dereth's
# TexMerge shape (docs/terrain-texture.md: 4 corner maps of tcode 8, 1 side map of tcode 9, road
# maps of rcode 9, 10, 8, 33 descriptors for types 0..32 with tiling 2) at a quarter of the size:
# base_tex_size 256 over 128 x 128 colour textures and 128 x 128 alpha maps, so a full-detail cell
# uses the same replicate walk (up = 2) as Dereth's 1024 over 512. The ids are aclight's own
# (0x05F0xxxx), made by `aclight synth assets`; names are DRW's TerrainTextureType names.
TERRAIN_NAMES = [
    "BarrenRock", "Grassland", "Ice", "LushGrass", "MarshSparseSwamp", "MudRichDirt",
    "ObsidianPlain", "PackedDirt", "PatchyDirt", "PatchyGrassland", "SandYellow", "SandGrey",
    "SandRockStrewn", "SedimentaryRock", "SemiBarrenRock", "Snow", "WaterRunning",
    "WaterStandingFresh", "WaterShallowSea", "WaterShallowStillSea", "WaterDeepSea", "ForestFloor",
    "FauxWaterRunning", "SeaSlime", "Argila", "Volcano1", "Volcano2", "BlueIce", "Moss", "DarkMoss",
    "Olthoi", "DesolateLands"]
# The renderer's palette albedo (src/gpu/scene.cpp terrain_albedo), as the types' colours.
TERRAIN_RGB = [
    (128, 118, 104), (112, 148, 74), (214, 232, 240), (82, 140, 60), (96, 112, 72), (112, 86, 60),
    (52, 48, 56), (150, 124, 92), (140, 122, 88), (126, 146, 84), (222, 200, 140), (180, 172, 156),
    (176, 160, 130), (150, 130, 112), (138, 132, 110), (244, 246, 250), (70, 120, 170),
    (64, 110, 150), (60, 118, 168), (66, 124, 160), (36, 72, 128), (84, 110, 56), (96, 100, 80),
    (120, 110, 100), (150, 140, 110), (140, 70, 50), (120, 60, 46), (160, 150, 130), (100, 110, 90),
    (130, 120, 80), (90, 80, 70), (110, 96, 80)]
TEXTURE_BASE = 0x05F00000   # + terrain type (32 = road)
CORNER_MAPS = [0x05F00100, 0x05F00101, 0x05F00102, 0x05F00103]
SIDE_MAP = 0x05F00110
ROAD_MAPS = [(9, 0x05F00120), (10, 0x05F00121), (8, 0x05F00122)]


def terrain():
    return {
        "terrain_types": [{"name": n, "color": argb(*TERRAIN_RGB[i]), "scene_types": []}
                          for i, n in enumerate(TERRAIN_NAMES)],
        "land_surf": {"selector": 0, "tex_merge": {
            "base_tex_size": 256,
            "corner_terrain_maps": [{"tcode": 8, "texture_id": "0x%08X" % t} for t in CORNER_MAPS],
            "side_terrain_maps": [{"tcode": 9, "texture_id": "0x%08X" % SIDE_MAP}],
            "road_maps": [{"rcode": c, "texture_id": "0x%08X" % t} for c, t in ROAD_MAPS],
            "terrain_desc": [{
                "terrain_type": t, "tex_gid": "0x%08X" % (TEXTURE_BASE + t), "tex_tiling": 2,
                "max_vert_bright": 0, "min_vert_bright": 0, "max_vert_saturate": 0,
                "min_vert_saturate": 0, "max_vert_hue": 0, "min_vert_hue": 0,
                "detail_tex_tiling": 4, "detail_tex_gid": 0} for t in range(33)],
        }},
    }


region = {
    "aclight_sample": (
        "aclight's embedded default region. Calendar: Dereth's. Day groups: Dereth's 20 "
        "in its order, names and keyframe counts, chance 5.0 each; tick 0.8 s, light "
        "tick 15 s. Day group 0 'Sunny': Dereth's measured keyframes (derived "
        "heading/pitch, night pitch 0.9) and sky objects; world_fog flags and alpha bytes chosen. "
        "Group 8 'Clear' keyframe 4: begin 0.27, fog 150..2400, 0xFFC3C8DC. Every other keyframe "
        "value (each group's 'aclight_sample' says which), the land_height_table (2*i) and the "
        "terrain texturing (ids 0x05F0xxxx) are SAMPLE data designed for aclight, not from any dat. Generated by data/make_builtin_region.py; see "
        "docs/sky.md."),
    "id": 0x13000000, "number": 1, "version": 3, "name": "Dereth",
    "land_defs": {"num_block_length": 255, "num_block_width": 255, "square_length": 24.0,
                  "lblock_length": 8, "vertex_per_cell": 1, "max_obj_height": 200.0,
                  "sky_height": 1000.0, "road_width": 5.0,
                  "land_height_table": [2.0 * i for i in range(256)]},
    "game_time": {
        "zero_time_of_year": 3600.0, "zero_year": 10, "day_length": 7620.0,
        "days_per_year": 360, "year_spec": "P.Y.",
        "times_of_day": [{"start": k / 16, "is_night": k <= 3 or k >= 14, "name": n}
                         for k, n in enumerate(HOURS)],
        "days_of_the_week": ["FirstDay", "StarDay", "EarthDay", "MoonsDay", "ElderDay", "Freeday"],
        "seasons": [{"start_date": 30 * i, "name": n} for i, n in enumerate(SEASONS)],
    },
    "parts_mask": 16,
    "sky": {"tick_size": 0.8, "light_tick_size": 15.0,
            "day_groups": dereth_day_groups()},
    "terrain": terrain(),
}

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "builtin_region.json")
with open(out, "w") as f:
    json.dump(region, f, indent=1)
    f.write("\n")
print("wrote", out)
