#include "render/textures.h"

#include <array>

#include "render/texture_patterns.h"

namespace evermap::sim::render {

namespace patterns {

Rgb PaletteColour(std::uint32_t h) {
  static constexpr std::array<std::array<float, 3>, 14> kPalette = {{
      {0.60f, 0.05f, 0.04f},  // red
      {0.04f, 0.12f, 0.45f},  // blue
      {0.05f, 0.32f, 0.08f},  // green
      {0.75f, 0.55f, 0.05f},  // ochre
      {0.02f, 0.02f, 0.02f},  // black
      {0.80f, 0.78f, 0.70f},  // cream
      {0.35f, 0.06f, 0.30f},  // purple
      {0.70f, 0.25f, 0.02f},  // orange
      {0.04f, 0.30f, 0.35f},  // teal
      {0.25f, 0.12f, 0.05f},  // brown
      {0.45f, 0.45f, 0.48f},  // grey
      {0.85f, 0.70f, 0.10f},  // yellow
      {0.12f, 0.05f, 0.02f},  // dark brown
      {0.55f, 0.30f, 0.35f},  // rose
  }};
  const auto& p = kPalette[h % kPalette.size()];
  return {p[0], p[1], p[2]};
}

}  // namespace patterns

PreparedMaterial PrepareMaterial(const Material& material) {
  using namespace patterns;
  PreparedMaterial p;
  p.m = material;
  const std::uint32_t seed = material.seed;
  p.seed_mix = Mix32(seed);
  switch (material.texture) {
    case Texture::kPaint: p.aux_mix = Mix32(seed ^ 0xa11ceU); break;
    case Texture::kCarpet: p.aux_mix = Mix32(seed + 7U); break;
    case Texture::kBooks: p.aux_mix = Mix32(seed ^ 0xb00cU); break;
    case Texture::kPoster:
      p.aux_mix = Mix32(PosterSeed(seed));
      p.background = PosterBackground(material);
      break;
    case Texture::kScreen: p.windows = ScreenWindows(seed); break;
    case Texture::kCardboard: p.label_faces = LabelFaces(seed); break;
    default: break;
  }
  return p;
}

SurfaceSample EvaluateTexture(const PreparedMaterial& m, const FaceCoords& c) {
  SurfaceSample s;
  EvaluateTextureN(m, c, &c.u, &c.v, 1, &s);
  return s;
}

void EvaluateTextureN(const PreparedMaterial& m, const FaceCoords& face, const float* u, const float* v, int n,
                      SurfaceSample* out) {
  using namespace patterns;
  switch (m.m.texture) {
    case Texture::kPlain:
      for (int k = 0; k < n; ++k) out[k] = SurfaceSample{m.m.albedo, false};
      break;
    case Texture::kPaint: PaintN(m, face, u, v, n, out); break;
    case Texture::kWood: WoodN(m, face, u, v, n, out); break;
    case Texture::kFabric: FabricN(m, face, u, v, n, out); break;
    case Texture::kCarpet: CarpetN(m, face, u, v, n, out); break;
    case Texture::kCeiling: CeilingN(m, face, u, v, n, out); break;
    case Texture::kBooks: BooksN(m, face, u, v, n, out); break;
    case Texture::kPoster: PosterN(m, face, u, v, n, out); break;
    case Texture::kWindow: WindowN(m, face, u, v, n, out); break;
    case Texture::kMetal: MetalN(m, face, u, v, n, out); break;
    case Texture::kScreen: ScreenN(m, face, u, v, n, out); break;
    case Texture::kFoliage: FoliageN(m, face, u, v, n, out); break;
    case Texture::kSkin: SkinN(m, face, u, v, n, out); break;
    case Texture::kCardboard: CardboardN(m, face, u, v, n, out); break;
  }
}

}  // namespace evermap::sim::render
