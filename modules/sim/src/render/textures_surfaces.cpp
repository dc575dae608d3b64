// Large surfaces: walls, floors, ceilings, furniture materials.
#include <cmath>

#include "render/texture_patterns.h"

namespace evermap::sim::render::patterns {
namespace {

bool IsSide(const FaceCoords& c) { return c.face != kFaceTop && c.face != kFaceBottom; }

// Points per pass of the branch-free loops (a packet tile).
constexpr int kChunk = 16;

}  // namespace

namespace {

// Paint: low-frequency blotches (value noise, 0.5 m lattice) plus sparse
// crisp scuffs and marks in the lower 1.3 m of walls.
// The scuff of a 45 x 30 cm cell, if it has one.
struct Scuff {
  bool present;
  float ou, ov, ru, rv;
};
using ScuffMemo = CellMemo<Scuff, 4>;

Rgb Paint(const PreparedMaterial& p, const FaceCoords& c, NoiseMemo& noise, ScuffMemo& scuffs) {
  const Material& m = p.m;
  const float blotch = ValueNoiseMemo(noise, p.seed_mix, c.u * (1.0f / 0.5f), c.v * (1.0f / 0.5f));
  Rgb a = m.albedo * (0.88f + 0.2f * blotch);
  constexpr float cu = 0.45f, cv = 0.3f;
  if (c.v >= 1.3f) return a;
  const std::int32_t iu = FloorInt(c.u * (1.0f / cu)), iv = FloorInt(c.v * (1.0f / cv));
  const Scuff s = scuffs.Get(iu, iv, [&p](std::int32_t i, std::int32_t j) {
    const std::uint32_t h = HashMixed(p.aux_mix, i, j);  // seed ^ 0xa11ce
    Scuff out{Unit(h) < 0.14f, 0.0f, 0.0f, 0.0f, 0.0f};
    if (out.present) {
      out.ou = (static_cast<float>(i) + 0.25f + 0.5f * Unit2(h)) * cu;
      out.ov = (static_cast<float>(j) + 0.3f + 0.4f * Unit(Mix32(h))) * cv;
      out.ru = 0.04f + 0.1f * Unit(Mix32(h + 1U));
      out.rv = 0.012f + 0.02f * Unit(Mix32(h + 2U));
    }
    return out;
  });
  if (s.present && InEllipse(c.u - s.ou, c.v - s.ov, s.ru, s.rv)) a *= 0.72f;
  return a;
}

// Wood: planks ~18 cm wide along u with per-plank tone, 1 cm seams, and
// slanted grain stripes of ~2.5 cm period.
Rgb Wood(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  const float plank_w = std::max(0.12f, 1.8f * m.pattern_scale_m);
  const std::int32_t plank = FloorInt(c.v / plank_w);
  const float in_plank = c.v - static_cast<float>(plank) * plank_w;
  const std::uint32_t h = HashMixed(p.seed_mix, plank);
  Rgb a = m.albedo * (0.85f + 0.3f * Unit(h));
  const float slope = 0.04f * (Unit(Mix32(h)) - 0.5f);  // grain slightly slanted per plank
  const float ring = (in_plank + slope * c.u) * (1.0f / 0.025f) + 7.0f * Unit2(h);
  const float f = ring - Floor(ring);
  if (f < 0.35f) a *= 0.82f;
  if (in_plank < 0.01f) a *= 0.55f;
  return a;
}

// Fabric: a low-contrast weave of >= 1.5 cm period, mottled, with stitched
// panel seams every ~25 cm.
Rgb Fabric(const PreparedMaterial& p, const FaceCoords& c, NoiseMemo& noise) {
  const Material& m = p.m;
  const float period = std::max(0.015f, 0.2f * m.pattern_scale_m);
  const std::int32_t iu = FloorInt(c.u / period), iv = FloorInt(c.v / period);
  const bool warp_up = ((iu + iv) & 1) == 0;
  Rgb a = m.albedo * (warp_up ? 1.0f : 0.9f);
  a *= 0.9f + 0.2f * ValueNoiseMemo(noise, p.seed_mix, c.u * (1.0f / 0.2f), c.v * (1.0f / 0.2f));
  constexpr float seam = 0.25f;
  const float su = c.u - Floor(c.u * (1.0f / seam)) * seam;
  if (su < 0.008f) a *= 0.6f;
  return a;
}

// Ceiling: 60 cm tiles, 2 cm grey grid, some tiles are white lamp panels
// with a frame, a faint per-tile tone on the rest. (Branches: a
// branch-free version does not vectorise and is slower.) A tile's points
// share one or two ceiling tiles: their hashes come through a memo.
// A ceiling tile: a lamp panel, or plain with its tone.
struct CeilingTile {
  bool lamp;
  Rgb tone;
};

Rgb Ceiling(const PreparedMaterial& p, const FaceCoords& c, CellMemo<CeilingTile, 4>& tiles) {
  const Material& m = p.m;
  constexpr float tile = 0.6f;
  const std::int32_t tu = FloorInt(c.u * (1.0f / tile)), tv = FloorInt(c.v * (1.0f / tile));
  const float lu = c.u - static_cast<float>(tu) * tile, lv = c.v - static_cast<float>(tv) * tile;
  if (lu < 0.02f || lv < 0.02f) return m.albedo * 0.55f;
  const CeilingTile t = tiles.Get(tu, tv, [&p](std::int32_t i, std::int32_t j) {
    const std::uint32_t h = HashMixed(p.seed_mix, i, j);
    return CeilingTile{Unit(h) < 0.12f, p.m.albedo * (0.92f + 0.08f * Unit2(h))};
  });
  if (t.lamp) {
    if (lu < 0.06f || lv < 0.06f || lu > tile - 0.04f || lv > tile - 0.04f) return m.albedo * 0.8f;
    return {1.0f, 1.0f, 0.97f};
  }
  return t.tone;
}

// Metal: brushed streaks; tall side faces get drawer seams every 30 cm with
// a dark handle bar under each seam.
Rgb Metal(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  Rgb a = m.albedo * (0.9f + 0.12f * ValueNoiseMixed(p.seed_mix, c.u * (1.0f / 0.4f), c.v * (1.0f / 0.03f)));
  if (IsSide(c) && c.height > 0.45f && c.width > 0.25f) {
    constexpr float drawer = 0.3f;
    const float lv = c.v - Floor(c.v * (1.0f / drawer)) * drawer;
    if (lv < 0.01f) return a * 0.35f;
    const float mid = 0.5f * c.width;
    if (lv > drawer - 0.07f && lv < drawer - 0.05f && std::fabs(c.u - mid) < 0.06f) return a * 0.25f;
  }
  return a;
}

Rgb Skin(const PreparedMaterial& p, const FaceCoords& c, NoiseMemo& noise) {
  return p.m.albedo * (0.92f + 0.12f * ValueNoiseMemo(noise, p.seed_mix, c.u * (1.0f / 0.1f), c.v * (1.0f / 0.1f)));
}

}  // namespace

// Carpet: 50 cm tiles with per-tile tone and alternating pile direction
// stripes, dark tile joints, sparse 2-3 cm speckles.
// Carpet covers the most pixels, so its loop is written without branches
// (every lane computes every term and selects) and vectorises. A factor of
// 1 where a branch would not multiply keeps the values exact.
void CarpetN(const PreparedMaterial& p, const FaceCoords&, const float* u, const float* v, int n,
             SurfaceSample* out) {
  constexpr float tile = 0.5f, sp = 0.04f;
  const Rgb albedo = p.m.albedo;
  const std::uint32_t seed = p.seed_mix, speck_seed = p.aux_mix;  // aux: seed + 7
  for (int k0 = 0; k0 < n; k0 += kChunk) {
    const int m = std::min(kChunk, n - k0);
    float r[kChunk], g[kChunk], b[kChunk];
    for (int k = 0; k < m; ++k) {
      const float cu = u[k0 + k], cv = v[k0 + k];
      const std::int32_t tu = FloorInt(cu * (1.0f / tile)), tv = FloorInt(cv * (1.0f / tile));
      const float lu = cu - static_cast<float>(tu) * tile, lv = cv - static_cast<float>(tv) * tile;
      const std::uint32_t h = HashMixed(seed, tu, tv);
      const float tone = 0.88f + 0.24f * Unit(h);
      const float along = ((tu + tv) & 1) ? lu : lv;
      const float stripe = along * (1.0f / 0.05f);
      const float pile = stripe - Floor(stripe) < 0.5f ? 0.93f : 1.0f;
      const std::int32_t su = FloorInt(cu * (1.0f / sp)), sv = FloorInt(cv * (1.0f / sp));
      const std::uint32_t hs = HashMixed(speck_seed, su, sv);
      const float du = cu - (static_cast<float>(su) + 0.5f) * sp, dv = cv - (static_cast<float>(sv) + 0.5f) * sp;
      const bool speck = Unit(hs) < 0.12f && du * du + dv * dv < 0.012f * 0.012f;
      const float speckle = speck ? (Unit2(hs) < 0.5f ? 0.7f : 1.3f) : 1.0f;
      const float joint = (lu < 0.012f || lv < 0.012f) ? 0.65f : 1.0f;
      r[k] = albedo.x() * tone * pile * speckle * joint;
      g[k] = albedo.y() * tone * pile * speckle * joint;
      b[k] = albedo.z() * tone * pile * speckle * joint;
    }
    for (int k = 0; k < m; ++k) out[k0 + k] = SurfaceSample{Rgb(r[k], g[k], b[k]), false};
  }
}

// The other patterns over n points of a face (see Sweep).
void PaintN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  NoiseMemo noise;
  ScuffMemo scuffs;
  Sweep([&](const PreparedMaterial& q, const FaceCoords& f) { return Paint(q, f, noise, scuffs); }, p, c, u, v, n,
        out);
}
void WoodN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Wood(q, f); }, p, c, u, v, n, out);
}
void FabricN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  NoiseMemo noise;
  Sweep([&](const PreparedMaterial& q, const FaceCoords& f) { return Fabric(q, f, noise); }, p, c, u, v, n, out);
}
void CeilingN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
              SurfaceSample* out) {
  CellMemo<CeilingTile, 4> tiles;
  Sweep([&](const PreparedMaterial& q, const FaceCoords& f) { return Ceiling(q, f, tiles); }, p, c, u, v, n, out);
}
void MetalN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Metal(q, f); }, p, c, u, v, n, out);
}
void SkinN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  NoiseMemo noise;
  Sweep([&](const PreparedMaterial& q, const FaceCoords& f) { return Skin(q, f, noise); }, p, c, u, v, n, out);
}

}  // namespace evermap::sim::render::patterns
