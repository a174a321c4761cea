// One frame's VDB: droplets level set, optional velocity and points, metadata, atomic write.
#include "rivulet/io/vdb_writer.h"

#include <openvdb/io/Archive.h>
#include <openvdb/openvdb.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/io/vdb_level_set.h"
#include "rivulet/io/vdb_points.h"
#include "rivulet/sim/on_pane.h"

namespace rivulet::io {

namespace {

void insert_metadata(openvdb::MetaMap& meta, const AovHeader& h) {
  meta.insertMeta(kAttrFrame, openvdb::Int32Metadata(h.frame));
  meta.insertMeta(kAttrPaneSize,
                  openvdb::Vec2DMetadata(openvdb::Vec2d(h.pane_width_m, h.pane_height_m)));
  meta.insertMeta(kAttrDropsSide, openvdb::StringMetadata(sim::drops_side_name(h.drops_side)));
  meta.insertMeta(kAttrGlassThickness, openvdb::DoubleMetadata(h.glass_thickness_m));
  meta.insertMeta(kAttrVersion, openvdb::StringMetadata(h.version));
  meta.insertMeta(kAttrConfigHash, openvdb::StringMetadata(h.config_hash));
  meta.insertMeta(kAttrCommandLine, openvdb::StringMetadata(h.command_line));
  meta.insertMeta("framesPerSecond", openvdb::DoubleMetadata(h.fps));
}

// The archive openvdb::io::File::write makes (seekable, grid offsets, the library's default
// compression), but into a stream this file checks: File::write ignores a failed write, which on
// a full disk left a cut or empty VDB under its final name.
class CheckedArchive : public openvdb::io::Archive {
 public:
  void write_file(const std::string& temp_path, const std::string& final_path,
                  const openvdb::GridPtrVec& grids, const openvdb::MetaMap& meta) const {
    std::ofstream os(temp_path, std::ios::binary | std::ios::trunc);
    if (!os) throw_write_error(final_path);
    Archive::write(os, grids, /*seekable=*/true, meta);
    os.flush();
    if (!os) throw_write_error(final_path);
    os.close();
    if (os.fail()) throw_write_error(final_path);
  }

 private:
  [[noreturn]] static void throw_write_error(const std::string& final_path) {
    const int error = errno;
    throw IoError(fmt::format("cannot write VDB '{}': {}", final_path,
                              error ? std::strerror(error) : "the write failed"));
  }
};

}  // namespace

void write_vdb(const std::string& path, const field::HeightField& field, const AovHeader& header,
               const VdbOptions& options) {
  LevelSetOptions lo;
  lo.voxel_m = options.voxel_m;
  lo.half_width_voxels = options.half_width_voxels;
  lo.face = header.drops_side;
  lo.glass_thickness_m = header.glass_thickness_m;
  lo.velocity = options.velocity;
  openvdb::GridPtrVec grids;
  try {
    const DropletGrids built = build_droplet_grids(field, lo);
    grids.push_back(built.droplets);
    if (built.velocity) {
      if (options.houdini_names) built.velocity->setName("vel");
      grids.push_back(built.velocity);
    }
    if (options.points) {
      std::vector<double> pscale_m;
      for (const field::CapShape& cap : field.caps()) pscale_m.push_back(cap.footprint_m);
      grids.push_back(build_drop_points(field.drops(), header.drops_side, header.glass_thickness_m,
                                        options.houdini_names ? &pscale_m : nullptr));
    }
    openvdb::MetaMap file_meta;
    insert_metadata(file_meta, header);
    for (const auto& g : grids) insert_metadata(*g, header);
    core::AtomicFile out(path);
    CheckedArchive().write_file(out.temp_path(), path, grids, file_meta);
    out.commit();
  } catch (Error& e) {
    if (e.message().find(path) == std::string::npos) e.add_context(fmt::format("VDB '{}'", path));
    throw;
  } catch (const std::exception& e) {
    throw IoError(fmt::format("cannot write VDB '{}': {}", path, e.what()));
  }
}

void write_vdb(const std::string& path, const std::vector<sim::Droplet>& drops,
               const AovHeader& header, const VdbOptions& options) {
  const std::vector<sim::Droplet> on_glass =
      sim::drops_on_pane(drops, header.pane_width_m, header.pane_height_m);
  const field::HeightField field(on_glass, nullptr);
  write_vdb(path, field, header, options);
}

}  // namespace rivulet::io
