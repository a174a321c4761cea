// EXR header report for `rivulet info`, through OpenEXR's Core C API (header parsing only: no
// pixel buffers are allocated, and the Core validates every attribute size against the file).
#include "rivulet/io/exr_info.h"

#include <array>
#include <cstdint>

#include <OpenEXR/ImfCompression.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rivulet/core/error.h"
#include "rivulet/io/exr_core.h"

namespace rivulet::io {

namespace {

using nlohmann::json;

json box2i_json(const exr_attr_box2i_t& b) {
  const std::int64_t width = std::int64_t{b.max.x} - b.min.x + 1;
  const std::int64_t height = std::int64_t{b.max.y} - b.min.y + 1;
  return {{"min", {b.min.x, b.min.y}},
          {"max", {b.max.x, b.max.y}},
          {"width", width},
          {"height", height}};
}

const char* pixel_type_name(exr_pixel_type_t t) {
  switch (t) {
    case EXR_PIXEL_UINT:
      return "uint";
    case EXR_PIXEL_HALF:
      return "half";
    case EXR_PIXEL_FLOAT:
      return "float";
    default:
      return "unknown";
  }
}

const char* storage_name(exr_storage_t s) {
  switch (s) {
    case EXR_STORAGE_SCANLINE:
      return "scanlineimage";
    case EXR_STORAGE_TILED:
      return "tiledimage";
    case EXR_STORAGE_DEEP_SCANLINE:
      return "deepscanline";
    case EXR_STORAGE_DEEP_TILED:
      return "deeptile";
    default:
      return "unknown";
  }
}

const char* line_order_name(int order) {
  switch (order) {
    case EXR_LINEORDER_INCREASING_Y:
      return "increasingY";
    case EXR_LINEORDER_DECREASING_Y:
      return "decreasingY";
    case EXR_LINEORDER_RANDOM_Y:
      return "randomY";
    default:
      return "unknown";
  }
}

std::string string_of(const exr_attr_string_t* s) {
  if (!s || !s->str || s->length <= 0) return {};
  return printable(std::string(s->str, static_cast<std::size_t>(s->length)));
}

template <class T, std::size_t N>
json array_json(const T (&values)[N]) {
  json a = json::array();
  for (const T& v : values) a.push_back(v);
  return a;
}

json channels_json(const exr_attr_chlist_t* list) {
  json channels = json::array();
  if (!list) return channels;
  for (int c = 0; c < list->num_channels; ++c) {
    const exr_attr_chlist_entry_t& e = list->entries[c];
    channels.push_back({{"name", string_of(&e.name)},
                        {"type", pixel_type_name(e.pixel_type)},
                        {"xSampling", e.x_sampling},
                        {"ySampling", e.y_sampling},
                        {"pLinear", e.p_linear != 0}});
  }
  return channels;
}

/// The value of one attribute as JSON (numbers, arrays, strings; previews and opaque data by
/// their size only).
json attribute_value(const exr_attribute_t& a) {
  switch (a.type) {
    case EXR_ATTR_BOX2I:
      return box2i_json(*a.box2i);
    case EXR_ATTR_BOX2F:
      return {{"min", {a.box2f->min.x, a.box2f->min.y}}, {"max", {a.box2f->max.x, a.box2f->max.y}}};
    case EXR_ATTR_CHLIST:
      return channels_json(a.chlist);
    case EXR_ATTR_CHROMATICITIES: {
      const auto& c = *a.chromaticities;
      return {{"red", {c.red_x, c.red_y}},
              {"green", {c.green_x, c.green_y}},
              {"blue", {c.blue_x, c.blue_y}},
              {"white", {c.white_x, c.white_y}}};
    }
    case EXR_ATTR_COMPRESSION:
      return exr_compression_name(a.uc);
    case EXR_ATTR_DOUBLE:
      return a.d;
    case EXR_ATTR_ENVMAP:
      return a.uc == EXR_ENVMAP_LATLONG ? "latlong" : "cube";
    case EXR_ATTR_FLOAT:
      return a.f;
    case EXR_ATTR_FLOAT_VECTOR: {
      json v = json::array();
      for (int i = 0; i < a.floatvector->length; ++i) v.push_back(a.floatvector->arr[i]);
      return v;
    }
    case EXR_ATTR_INT:
      return a.i;
    case EXR_ATTR_KEYCODE: {
      const auto& k = *a.keycode;
      return {{"filmMfcCode", k.film_mfc_code},
              {"filmType", k.film_type},
              {"prefix", k.prefix},
              {"count", k.count},
              {"perfOffset", k.perf_offset},
              {"perfsPerFrame", k.perfs_per_frame},
              {"perfsPerCount", k.perfs_per_count}};
    }
    case EXR_ATTR_LINEORDER:
      return line_order_name(a.uc);
    case EXR_ATTR_M33F:
      return array_json(a.m33f->m);
    case EXR_ATTR_M33D:
      return array_json(a.m33d->m);
    case EXR_ATTR_M44F:
      return array_json(a.m44f->m);
    case EXR_ATTR_M44D:
      return array_json(a.m44d->m);
    case EXR_ATTR_PREVIEW:
      return {{"width", a.preview->width}, {"height", a.preview->height}};
    case EXR_ATTR_RATIONAL:
      return {a.rational->num, a.rational->denom};
    case EXR_ATTR_STRING:
      return string_of(a.string);
    case EXR_ATTR_STRING_VECTOR: {
      json v = json::array();
      for (int i = 0; i < a.stringvector->n_strings; ++i) {
        v.push_back(string_of(&a.stringvector->strings[i]));
      }
      return v;
    }
    case EXR_ATTR_TILEDESC: {
      const auto& t = *a.tiledesc;
      const int level = EXR_GET_TILE_LEVEL_MODE(t);
      const char* levels[] = {"one level", "mipmap", "ripmap"};
      return {{"xSize", t.x_size},
              {"ySize", t.y_size},
              {"mode", level >= 0 && level < 3 ? levels[level] : "unknown"},
              {"roundUp", EXR_GET_TILE_ROUND_MODE(t) == EXR_TILE_ROUND_UP}};
    }
    case EXR_ATTR_TIMECODE:
      return {a.timecode->time_and_flags, a.timecode->user_data};
    case EXR_ATTR_V2I:
      return {a.v2i->x, a.v2i->y};
    case EXR_ATTR_V2F:
      return {a.v2f->x, a.v2f->y};
    case EXR_ATTR_V2D:
      return {a.v2d->x, a.v2d->y};
    case EXR_ATTR_V3I:
      return {a.v3i->x, a.v3i->y, a.v3i->z};
    case EXR_ATTR_V3F:
      return {a.v3f->x, a.v3f->y, a.v3f->z};
    case EXR_ATTR_V3D:
      return {a.v3d->x, a.v3d->y, a.v3d->z};
    case EXR_ATTR_OPAQUE:
      return {{"bytes", a.opaque->size}};
    default:
      return nullptr;
  }
}

json part_json(exr_const_context_t ctxt, int part, const std::string& path) {
  auto check = [&](exr_result_t rc, const char* what) {
    if (rc != EXR_ERR_SUCCESS) {
      throw IoError(fmt::format("'{}' is a damaged OpenEXR file: part {} {}: {}", path, part, what,
                                ExrCoreFile::error(rc)));
    }
  };
  json p;
  const char* name = nullptr;
  if (exr_get_name(ctxt, part, &name) == EXR_ERR_SUCCESS && name) p["name"] = printable(name);
  exr_storage_t storage{};
  check(exr_get_storage(ctxt, part, &storage), "storage");
  p["storage"] = storage_name(storage);
  exr_attr_box2i_t data{}, display{};
  check(exr_get_data_window(ctxt, part, &data), "dataWindow");
  check(exr_get_display_window(ctxt, part, &display), "displayWindow");
  p["dataWindow"] = box2i_json(data);
  p["displayWindow"] = box2i_json(display);
  exr_compression_t compression{};
  check(exr_get_compression(ctxt, part, &compression), "compression");
  p["compression"] = exr_compression_name(compression);
  const exr_attr_chlist_t* channels = nullptr;
  check(exr_get_channels(ctxt, part, &channels), "channels");
  p["channels"] = channels_json(channels);

  int count = 0;
  check(exr_get_attribute_count(ctxt, part, &count), "attribute count");
  json attributes = json::object();
  for (int i = 0; i < count; ++i) {
    const exr_attribute_t* a = nullptr;
    check(exr_get_attribute_by_index(ctxt, part, EXR_ATTR_LIST_FILE_ORDER, i, &a), "attribute");
    if (!a || !a->name) continue;
    attributes[printable(a->name)] = {{"type", printable(a->type_name ? a->type_name : "unknown")},
                                      {"value", attribute_value(*a)}};
  }
  p["attributes"] = std::move(attributes);
  return p;
}

}  // namespace

namespace {

constexpr std::array<const char*, 10> kCompressionNames = {"none",  "rle", "zips", "zip",  "piz",
                                                           "pxr24", "b44", "b44a", "dwaa", "dwab"};

}  // namespace

std::string exr_compression_name(int compression) {
  if (compression < 0 || compression >= static_cast<int>(kCompressionNames.size())) {
    return fmt::format("unknown ({})", compression);
  }
  return kCompressionNames[static_cast<std::size_t>(compression)];
}

int parse_exr_compression(const std::string& name, const std::string& option) {
  for (std::size_t i = 0; i < kCompressionNames.size(); ++i) {
    if (name == kCompressionNames[i]) return static_cast<int>(i);
  }
  throw UsageError(fmt::format("{} '{}' is unknown; expected one of {}", option, name,
                               fmt::join(kCompressionNames, ", ")));
}

bool exr_compression_is_lossy(int compression) {
  return compression >= Imf::PXR24_COMPRESSION && compression <= Imf::DWAB_COMPRESSION;
}

nlohmann::json exr_file_info(const std::string& path) {
  const ExrCoreFile file(path);
  if (!file.ok()) {
    const exr_result_t rc = file.result();
    if (rc == EXR_ERR_FILE_ACCESS) {
      throw IoError(fmt::format("cannot read '{}': {}", path, ExrCoreFile::error(rc)));
    }
    throw IoError(
        fmt::format("'{}' is not a readable OpenEXR file: {}", path, ExrCoreFile::error(rc)));
  }
  int parts = 0;
  if (exr_get_count(file.get(), &parts) != EXR_ERR_SUCCESS || parts < 1) {
    throw IoError(fmt::format("'{}' is a damaged OpenEXR file: it has no parts", path));
  }
  json info{{"path", path}, {"format", "OpenEXR"}, {"parts", json::array()}};
  for (int part = 0; part < parts; ++part)
    info["parts"].push_back(part_json(file.get(), part, path));
  return info;
}

}  // namespace rivulet::io
