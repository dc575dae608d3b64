// Objects with crisp, feature-rich patterns: books, posters, windows,
// screens, plants, parcels.
#include <cmath>

#include "render/texture_patterns.h"

namespace evermap::sim::render::patterns {
namespace {

bool IsSide(const FaceCoords& c) { return c.face != kFaceTop && c.face != kFaceBottom; }
bool IsLargeSide(const FaceCoords& c) { return IsSide(c) && c.width > 0.15f && c.height > 0.1f; }

// Boundary i of a row of books: nominal 4.5 cm spacing, jittered by +-1.5 cm
// (seed_mix: the material's mixed seed).
float BookBoundary(std::uint32_t seed_mix, std::int32_t level, std::int32_t i) {
  return 0.045f * static_cast<float>(i) + 0.03f * (Unit(HashMixed(seed_mix, level, i)) - 0.5f);
}

// A leaf's half length: no leaf reaches further from its centre (the
// margin covers rounding of the rotated ellipse test).
constexpr float kLeafReach = 0.046f;

}  // namespace


std::uint32_t PosterSeed(std::uint32_t seed) { return Mix32(seed + 0x9057e2U); }

Rgb PosterBackground(const Material& m) {
  const std::uint32_t seed = PosterSeed(m.seed);
  return (Unit(seed) < 0.5f) ? m.albedo : PaletteColour(seed) * 0.4f + Rgb(0.5f, 0.5f, 0.5f);
}

std::array<PreparedMaterial::ScreenWindow, 2> ScreenWindows(std::uint32_t seed) {
  std::array<PreparedMaterial::ScreenWindow, 2> out;
  for (std::int32_t w = 0; w < 2; ++w) {
    const std::uint32_t h = Hash(seed, w);
    PreparedMaterial::ScreenWindow& s = out[static_cast<std::size_t>(w)];
    s.x0 = 0.05f + 0.35f * Unit(h);
    s.y0 = 0.1f + 0.3f * Unit2(h);
    s.x1 = s.x0 + 0.35f + 0.2f * Unit(Mix32(h));
    s.y1 = s.y0 + 0.4f + 0.15f * Unit2(Mix32(h));
    s.title = PaletteColour(h) * 0.8f;
    s.text_seed = Mix32(h);
  }
  return out;
}

std::uint8_t LabelFaces(std::uint32_t seed) {
  std::uint8_t bits = 0;
  for (int face = 0; face < 6; ++face) {
    if (Unit(Hash(seed, face)) < 0.6f) bits = static_cast<std::uint8_t>(bits | (1U << face));
  }
  return bits;
}

namespace {

// Books: shelf levels of 38 cm, each a 2.5 cm board (the albedo, wood) then
// a row of spines 1.5..7.5 cm wide, 20..32 cm tall, palette colours with a
// dark or light title bar; gaps and the space above are the dark shelf back.
// Per book (level, i), all from its hash:
struct Book {
  float height;     // spine height above the board
  bool gap;         // no book here
  float bar0;       // bottom of the title bar
  Rgb bar;          // title bar colour
  bool band;        // a gold band low on the spine
  Rgb spine;
};

Book MakeBook(const PreparedMaterial& p, std::int32_t level, std::int32_t i) {
  Book b;
  const std::uint32_t h = HashMixed(p.aux_mix, level, i);  // seed ^ 0xb00c
  b.height = 0.2f + 0.12f * Unit2(h);
  b.gap = Unit(h) < 0.07f;
  const std::uint32_t ht = Mix32(h + 3U);
  b.bar0 = b.height * (0.55f + 0.2f * Unit(ht));
  b.bar = (ht & 1U) ? Rgb(0.02f, 0.02f, 0.02f) : Rgb(0.85f, 0.8f, 0.6f);
  b.band = ((ht >> 1) & 3U) == 0;
  b.spine = PaletteColour(Mix32(h)) * (0.65f + 0.35f * Unit(Mix32(h + 9U)));
  return b;
}

// One point; boundaries and books come through the tile's memos.
template <class Boundaries, class Books>
Rgb BookAt(const PreparedMaterial& p, const FaceCoords& c, Boundaries& boundaries, Books& books) {
  const Material& m = p.m;
  constexpr float level_h = 0.38f, board = 0.025f;
  const std::int32_t level = FloorInt(c.v * (1.0f / level_h));
  const float lv = c.v - static_cast<float>(level) * level_h;
  if (lv < board || c.u < 0.02f || c.u > c.width - 0.02f) return m.albedo;
  const auto boundary = [&](std::int32_t l, std::int32_t j) { return BookBoundary(p.seed_mix, l, j); };
  std::int32_t i = FloorInt(c.u * (1.0f / 0.045f));
  if (c.u < boundaries.Get(level, i, boundary)) --i;
  else if (c.u >= boundaries.Get(level, i + 1, boundary)) ++i;
  const Book b = books.Get(level, i, [&](std::int32_t l, std::int32_t j) { return MakeBook(p, l, j); });
  const float y = lv - board;
  if (b.gap || y > b.height) return Rgb(0.03f, 0.025f, 0.02f);
  if (y > b.bar0 && y < b.bar0 + 0.035f) return b.bar;
  if (b.band && y > 0.03f && y < 0.045f) return Rgb(0.8f, 0.7f, 0.2f);
  return b.spine;
}

// Posters: a seed-dependent background and a grid of cells (pattern_scale_m,
// >= 8 cm), each empty or holding a filled rectangle, circle, triangle, a
// block of text strokes or a cross glyph in a contrasting palette colour,
// inside a 2 cm white margin.
Rgb Poster(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  if (!IsLargeSide(c)) return m.albedo;
  const float margin = 0.02f;
  if (c.u < margin || c.v < margin || c.u > c.width - margin || c.v > c.height - margin) {
    return {0.85f, 0.85f, 0.82f};
  }
  const Rgb& background = p.background;
  const float cell = std::max(0.08f, m.pattern_scale_m);
  const std::int32_t iu = FloorInt(c.u / cell), iv = FloorInt(c.v / cell);
  const float lu = c.u / cell - static_cast<float>(iu), lv = c.v / cell - static_cast<float>(iv);
  const std::uint32_t h = HashMixed(p.aux_mix, iu, iv);  // Mix32(PosterSeed)
  const Rgb ink = PaletteColour(Mix32(h)) * 0.9f;
  const float du = lu - 0.5f, dv = lv - 0.5f;
  const float size = 0.3f + 0.15f * Unit2(h);  // half-size in cell units
  switch (h % 6U) {
    case 0: return background;
    case 1:
      return (std::fabs(du) < size && std::fabs(dv) < size * (0.6f + 0.4f * Unit(h))) ? ink : background;
    case 2: return (du * du + dv * dv < size * size) ? ink : background;
    case 3:  // upright triangle
      return (dv > -size && dv < size && std::fabs(du) < 0.5f * (size - dv)) ? ink : background;
    case 4: {  // text: three lines of words
      const float row = lv * 3.0f;
      const float in_row = row - Floor(row);
      if (in_row < 0.35f || in_row > 0.7f) return background;
      const std::int32_t word = FloorInt(lu * 3.0f);
      const std::uint32_t hw = Hash(h, FloorInt(row), word);
      const float wl = lu * 3.0f - static_cast<float>(word);
      return (Unit(hw) < 0.75f && wl < 0.8f) ? Rgb(0.03f, 0.03f, 0.03f) : background;
    }
    default:  // cross / plus glyph
      return ((std::fabs(du) < 0.1f && std::fabs(dv) < size) || (std::fabs(dv) < 0.1f && std::fabs(du) < size))
                 ? ink : background;
  }
}

// Windows: a frame (the albedo) 6 cm wide around panes of ~0.7 x 0.8 m;
// panes are flagged emissive. Thin faces are frame.
SurfaceSample Window(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  SurfaceSample s;
  s.albedo = m.albedo;
  if (!IsLargeSide(c)) return s;
  const float frame = 0.06f;
  const float cols = std::max(1.0f, std::round(c.width * (1.0f / 0.7f)));
  const float rows = std::max(1.0f, std::round(c.height * (1.0f / 0.8f)));
  const float pw = c.width / cols, ph = c.height / rows;
  const float lu = c.u - Floor(c.u / pw) * pw, lv = c.v - Floor(c.v / ph) * ph;
  const float half = 0.5f * frame;
  s.window_pane = lu > half && lu < pw - half && lv > half && lv < ph - half &&
                  c.u > frame && c.u < c.width - frame && c.v > frame && c.v < c.height - frame;
  return s;
}

// Screens: black 1.5 cm bezel, a desktop colour and up to two application
// windows with title bars and text lines; other faces are dark plastic.
Rgb Screen(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  const Rgb plastic(0.03f, 0.03f, 0.035f);
  if (!IsLargeSide(c)) return plastic;
  const float bezel = 0.015f;
  if (c.u < bezel || c.v < bezel || c.u > c.width - bezel || c.v > c.height - bezel) return plastic;
  const float x = (c.u - bezel) / (c.width - 2 * bezel), y = (c.v - bezel) / (c.height - 2 * bezel);
  Rgb out = m.albedo * 0.6f + Rgb(0.02f, 0.05f, 0.15f);
  for (const PreparedMaterial::ScreenWindow& w : p.windows) {
    const float x0 = w.x0, y0 = w.y0, x1 = w.x1, y1 = w.y1;
    if (!InRect(x, y, x0, y0, x1, y1)) continue;
    if (y > y1 - 0.1f) return w.title;  // title bar
    const float row = (y1 - 0.1f - y) * c.height * (1.0f / 0.02f);
    out = Rgb(0.8f, 0.8f, 0.78f);
    if (row - Floor(row) < 0.5f && x > x0 + 0.05f &&
        x < x1 - 0.05f - 0.2f * Unit(HashMixed(w.text_seed, FloorInt(row)))) {
      out = Rgb(0.1f, 0.1f, 0.12f);
    }
  }
  return out;
}

// Foliage: one leaf (rotated ellipse) per 6 cm cell, tested over the 3 x 3
// neighbourhood so leaves overlap (where they do, the larger hash is on
// top); dark green gaps between them. The cheap tests (hash order, reach)
// run first: most neighbours never need their leaf direction.
Rgb Foliage(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  const float cell = 0.06f;
  const std::int32_t iu = FloorInt(c.u / cell), iv = FloorInt(c.v / cell);
  Rgb out(0.02f, 0.05f, 0.015f);
  std::uint32_t best = 0;
  for (std::int32_t a = -1; a <= 1; ++a) {
    for (std::int32_t b = -1; b <= 1; ++b) {
      const std::uint32_t h = HashMixed(p.seed_mix, iu + a, iv + b);
      if (h <= best) continue;
      const float cu = (static_cast<float>(iu + a) + Unit(h)) * cell;
      const float du = c.u - cu;
      if (std::fabs(du) >= kLeafReach) continue;
      const float cv = (static_cast<float>(iv + b) + Unit2(h)) * cell;
      const float dv = c.v - cv;
      if (std::fabs(dv) >= kLeafReach) continue;
      const std::uint32_t hd = Mix32(h);  // leaf direction: a hashed unit vector
      const float dx = Unit(hd) - 0.5f, dy = Unit2(hd) - 0.5f;
      const float inv = 1.0f / std::sqrt(dx * dx + dy * dy + 1e-6f);
      const float ca = dx * inv, sa = dy * inv;
      const float pu = ca * du + sa * dv, pv = -sa * du + ca * dv;
      if (InEllipse(pu, pv, 0.045f, 0.018f)) {
        best = h;
        out = m.albedo * (0.55f + 0.6f * Unit(Mix32(h + 1U)));
      }
    }
  }
  return out;
}

// Cardboard: mottled brown, a 5 cm band of pale tape across the middle of
// each face, and on some side faces a white label with black lines.
Rgb Cardboard(const PreparedMaterial& p, const FaceCoords& c) {
  const Material& m = p.m;
  Rgb a = m.albedo * (0.9f + 0.12f * ValueNoiseMixed(p.seed_mix, c.u * (1.0f / 0.25f), c.v * (1.0f / 0.25f)));
  const float tape_axis = IsSide(c) ? c.v - 0.5f * c.height : c.u - 0.5f * c.width;
  if (std::fabs(tape_axis) < 0.025f) return Rgb(0.72f, 0.68f, 0.55f);
  if (IsSide(c) && ((p.label_faces >> c.face) & 1U) && c.width > 0.2f && c.height > 0.15f) {
    const float u0 = c.width - 0.14f, v0 = 0.03f;
    if (InRect(c.u, c.v, u0, v0, u0 + 0.11f, v0 + 0.08f)) {
      const float line = (c.v - v0 - 0.01f) * (1.0f / 0.02f);
      const bool ink = line > 0.0f && line < 3.0f && line - Floor(line) < 0.5f && c.u < u0 + 0.09f;
      return ink ? Rgb(0.02f, 0.02f, 0.02f) : Rgb(0.9f, 0.9f, 0.88f);
    }
  }
  return a;
}

}  // namespace

// The patterns over n points of a face (see Sweep).
// Books over a tile: the boundaries and books of its points are hashed once.
void BooksN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  if (!IsLargeSide(c)) {
    for (int k = 0; k < n; ++k) out[k] = SurfaceSample{p.m.albedo, false};
    return;
  }
  CellMemo<float, 8> boundaries;
  CellMemo<Book, 6> books;
  FaceCoords f = c;
  for (int k = 0; k < n; ++k) {
    f.u = u[k];
    f.v = v[k];
    out[k] = SurfaceSample{BookAt(p, f, boundaries, books), false};
  }
}
void PosterN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Poster(q, f); }, p, c, u, v, n, out);
}
void WindowN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Window(q, f); }, p, c, u, v, n, out);
}
void ScreenN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Screen(q, f); }, p, c, u, v, n, out);
}
// Foliage over a tile: its points nearly always lie in one or two 6 cm
// cells, so the leaves of their neighbourhoods (hash, centre; direction
// when first needed) are computed once into a table and each point runs
// the same tests as Foliage() on it. Same arithmetic, so the same pixels.
void FoliageN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  constexpr float cell = 0.06f;
  constexpr int kMaxSide = 5;  // table of up to 5 x 5 cells (points in 3 x 3 cells)
  struct Leaf {
    std::uint32_t h;
    float cu, cv, ca, sa;
    bool has_direction;
  };
  std::int32_t cells_u[16], cells_v[16];
  if (n <= 0 || n > 16) {
    Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Foliage(q, f); }, p, c, u, v, n, out);
    return;
  }
  std::int32_t u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;
  for (int k = 0; k < n; ++k) {
    cells_u[k] = FloorInt(u[k] / cell);
    cells_v[k] = FloorInt(v[k] / cell);
    u_lo = k == 0 ? cells_u[k] : std::min(u_lo, cells_u[k]);
    u_hi = k == 0 ? cells_u[k] : std::max(u_hi, cells_u[k]);
    v_lo = k == 0 ? cells_v[k] : std::min(v_lo, cells_v[k]);
    v_hi = k == 0 ? cells_v[k] : std::max(v_hi, cells_v[k]);
  }
  if (u_hi - u_lo + 3 > kMaxSide || v_hi - v_lo + 3 > kMaxSide) {
    Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Foliage(q, f); }, p, c, u, v, n, out);
    return;
  }
  const std::int32_t iu0 = u_lo - 1, iv0 = v_lo - 1;
  const int side_u = u_hi - u_lo + 3, side_v = v_hi - v_lo + 3;
  Leaf leaves[kMaxSide * kMaxSide];
  for (int b = 0; b < side_v; ++b) {
    for (int a = 0; a < side_u; ++a) {
      Leaf& l = leaves[b * kMaxSide + a];
      l.h = HashMixed(p.seed_mix, iu0 + a, iv0 + b);
      l.cu = (static_cast<float>(iu0 + a) + Unit(l.h)) * cell;
      l.cv = (static_cast<float>(iv0 + b) + Unit2(l.h)) * cell;
      l.has_direction = false;
    }
  }
  const Rgb gap(0.02f, 0.05f, 0.015f);
  for (int k = 0; k < n; ++k) {
    const float pu_k = u[k], pv_k = v[k];
    const int a0 = cells_u[k] - 1 - iu0, b0 = cells_v[k] - 1 - iv0;
    std::uint32_t best = 0;
    for (int b = b0; b <= b0 + 2; ++b) {
      for (int a = a0; a <= a0 + 2; ++a) {
        Leaf& l = leaves[b * kMaxSide + a];
        if (l.h <= best) continue;
        const float du = pu_k - l.cu;
        if (std::fabs(du) >= kLeafReach) continue;
        const float dv = pv_k - l.cv;
        if (std::fabs(dv) >= kLeafReach) continue;
        if (!l.has_direction) {  // leaf direction: a hashed unit vector
          const std::uint32_t hd = Mix32(l.h);
          const float dx = Unit(hd) - 0.5f, dy = Unit2(hd) - 0.5f;
          const float inv = 1.0f / std::sqrt(dx * dx + dy * dy + 1e-6f);
          l.ca = dx * inv;
          l.sa = dy * inv;
          l.has_direction = true;
        }
        const float pu = l.ca * du + l.sa * dv, pv = -l.sa * du + l.ca * dv;
        if (InEllipse(pu, pv, 0.045f, 0.018f)) best = l.h;
      }
    }
    out[k] = SurfaceSample{best == 0 ? gap : Rgb(p.m.albedo * (0.55f + 0.6f * Unit(Mix32(best + 1U)))), false};
  }
}
void CardboardN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  Sweep([](const PreparedMaterial& q, const FaceCoords& f) { return Cardboard(q, f); }, p, c, u, v, n, out);
}

}  // namespace evermap::sim::render::patterns
