// Cryptomatte hashing, ranking and metadata (Cryptomatte specification 1.2, Psyop; MurmurHash3
// by Austin Appleby). See cryptomatte.h.
#include "rivulet/comp/cryptomatte.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <set>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>
#include <nlohmann/json.hpp>

namespace rivulet::comp {

namespace {

constexpr int kSamples = 3;  // per axis, per plate pixel

std::uint32_t rotl32(std::uint32_t x, int r) {
  return (x << r) | (x >> (32 - r));
}

std::uint32_t fmix32(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

// The drops seen in one pixel, with the coverage each gathered (few: a linear list).
struct PixelDrops {
  std::array<std::pair<float, float>, kSamples * kSamples> drops{};
  int count = 0;
  void add(float id, float coverage) {
    for (int k = 0; k < count; ++k) {
      if (drops[k].first == id) {
        drops[k].second += coverage;
        return;
      }
    }
    drops[count++] = {id, coverage};
  }
};

}  // namespace

std::uint32_t murmur3_x86_32(const std::string& data, std::uint32_t seed) {
  constexpr std::uint32_t c1 = 0xcc9e2d51u, c2 = 0x1b873593u;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t len = data.size(), blocks = len / 4;
  std::uint32_t h = seed;
  for (std::size_t b = 0; b < blocks; ++b) {
    const unsigned char* p = bytes + b * 4;
    std::uint32_t k = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
                      std::uint32_t(p[3]) << 24;
    k = rotl32(k * c1, 15) * c2;
    h = rotl32(h ^ k, 13) * 5 + 0xe6546b64u;
  }
  const unsigned char* tail = bytes + blocks * 4;
  std::uint32_t k = 0;
  switch (len & 3) {
    case 3:
      k ^= std::uint32_t(tail[2]) << 16;
      [[fallthrough]];
    case 2:
      k ^= std::uint32_t(tail[1]) << 8;
      [[fallthrough]];
    case 1:
      k ^= tail[0];
      h ^= rotl32(k * c1, 15) * c2;
      break;
    default:
      break;
  }
  return fmix32(h ^ static_cast<std::uint32_t>(len));
}

std::uint32_t cryptomatte_id_bits(const std::string& name) {
  std::uint32_t h = murmur3_x86_32(name);
  const std::uint32_t exponent = (h >> 23) & 0xffu;
  if (exponent == 0 || exponent == 255) h ^= 1u << 23;
  return h;
}

float cryptomatte_id(const std::string& name) {
  const std::uint32_t bits = cryptomatte_id_bits(name);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::string drop_name(std::uint64_t drop_id) {
  return fmt::format("drop {}", drop_id);
}

std::string cryptomatte_key(const std::string& layer) {
  return fmt::format("{:08x}", murmur3_x86_32(layer)).substr(0, 7);
}

PlateCryptomatte plate_cryptomatte(const PaneIds& ids, const PaneGeometry& geometry,
                                   const io::PixelBox& display, const io::PixelBox& window,
                                   const Homography* pin) {
  PlateCryptomatte out;
  out.window = window;
  if (window.empty()) return out;
  const std::size_t row = static_cast<std::size_t>(window.width());
  out.pairs.assign(row * window.height() * PlateCryptomatte::kFloats, 0.0f);
  std::set<std::uint64_t> present;
  for (float id : ids.ids) {
    if (id > 0 && std::isfinite(id)) present.insert(static_cast<std::uint64_t>(id));
  }
  out.drop_ids.assign(present.begin(), present.end());
  if (ids.width <= 0 || ids.height <= 0 || present.empty()) return out;
  const Homography to_virtual = pin ? pin->inverse() : Homography();
  const double texel_w = ids.pane_width_m / ids.width;
  const double texel_h = ids.pane_height_m / ids.height;
  constexpr float kWeight = 1.0f / (kSamples * kSamples);
  tbb::parallel_for(window.min_y, window.max_y + 1, [&](int y) {
    for (int x = window.min_x; x <= window.max_x; ++x) {
      PixelDrops seen;
      for (int sy = 0; sy < kSamples; ++sy) {
        for (int sx = 0; sx < kSamples; ++sx) {
          const Vec2 p(x - display.min_x + (sx + 0.5) / kSamples,
                       y - display.min_y + (sy + 0.5) / kSamples);
          const Vec2 v = pin ? to_virtual.apply(p) : p;
          const Vec2 pane = geometry.pixel_to_pane(v.x, v.y);
          const long i = static_cast<long>(std::floor(pane.x / texel_w));
          const long j = static_cast<long>(std::floor((ids.pane_height_m - pane.y) / texel_h));
          if (i < 0 || j < 0 || i >= ids.width || j >= ids.height) continue;
          const std::size_t k = static_cast<std::size_t>(j) * ids.width + i;
          const float id = ids.ids[k];
          const float a = k < ids.coverage.size() ? ids.coverage[k] : 1.0f;
          if (!(id > 0) || !std::isfinite(id) || !(a > 0)) continue;
          seen.add(id, std::min(a, 1.0f) * kWeight);
        }
      }
      std::sort(seen.drops.begin(), seen.drops.begin() + seen.count,
                [](const auto& a, const auto& b) {
                  return a.second != b.second ? a.second > b.second : a.first < b.first;
                });
      float* o = out.pairs.data() +
                 (static_cast<std::size_t>(y - window.min_y) * row + (x - window.min_x)) *
                     PlateCryptomatte::kFloats;
      for (int r = 0; r < std::min(seen.count, PlateCryptomatte::kRanks); ++r) {
        o[2 * r] = cryptomatte_id(drop_name(static_cast<std::uint64_t>(seen.drops[r].first)));
        o[2 * r + 1] = seen.drops[r].second;
      }
    }
  });
  return out;
}

void hold_out_cryptomatte(PlateCryptomatte& layer, const HoldoutMatte& matte) {
  const io::PixelBox& win = layer.window;
  if (layer.pairs.empty()) return;
  for (int y = win.min_y; y <= win.max_y; ++y) {
    for (int x = win.min_x; x <= win.max_x; ++x) {
      if (x < matte.display.min_x || y < matte.display.min_y || x > matte.display.max_x ||
          y > matte.display.max_y)
        continue;
      const float keep = 1.0f - matte.at(x, y);
      float* o = layer.pairs.data() +
                 (static_cast<std::size_t>(y - win.min_y) * win.width() + (x - win.min_x)) *
                     PlateCryptomatte::kFloats;
      for (int r = 0; r < PlateCryptomatte::kRanks; ++r) o[2 * r + 1] *= keep;
    }
  }
}

std::vector<std::pair<std::string, std::string>> cryptomatte_metadata(
    const std::vector<std::uint64_t>& drop_ids) {
  nlohmann::ordered_json manifest = nlohmann::ordered_json::object();
  for (std::uint64_t id : drop_ids) {
    const std::string name = drop_name(id);
    manifest[name] = fmt::format("{:08x}", cryptomatte_id_bits(name));
  }
  const std::string prefix = "cryptomatte/" + cryptomatte_key(kCryptoLayer) + "/";
  return {{prefix + "name", kCryptoLayer},
          {prefix + "hash", "MurmurHash3_32"},
          {prefix + "conversion", "uint32_to_float32"},
          {prefix + "manifest", manifest.dump()}};
}

}  // namespace rivulet::comp
