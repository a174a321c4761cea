// Checkpoint files: portable binary serialisation of SimState (DESIGN.md "Determinism").
#include "rivulet/sim/checkpoint.h"

#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"

namespace rivulet::sim {

namespace {

constexpr char kMagic[8] = {'R', 'V', 'L', 'T', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kVersion = 4;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  void u64(std::uint64_t v) { put(v); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    u64(bits);
  }
  void u32(std::uint32_t v) { put(v); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  template <class T>  // little-endian, whatever the machine
  void put(T v) {
    for (std::size_t b = 0; b < sizeof(T); ++b)
      out_.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
  }
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& data, const std::string& path) : data_(data), path_(path) {}
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() {
    const std::uint64_t bits = u64();
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // A count of items of `item_bytes` each that the rest of the data holds (divided, not
  // multiplied: a damaged count times the size wrapped round to a small number).
  std::uint64_t count(std::uint64_t item_bytes) {
    const std::uint64_t n = u64();
    if (n > (data_.size() - pos_) / item_bytes) {
      throw IoError(path_ + ": checkpoint is truncated or damaged");
    }
    return n;
  }
  std::size_t pos() const { return pos_; }

 private:
  template <class T>  // little-endian, whatever the machine
  T get() {
    need(sizeof(T));
    T v = 0;
    for (std::size_t b = 0; b < sizeof(T); ++b)
      v |= static_cast<T>(static_cast<unsigned char>(data_[pos_ + b])) << (8 * b);
    pos_ += sizeof(T);
    return v;
  }
  void need(std::uint64_t n) const {
    if (n > data_.size() - pos_) throw IoError(path_ + ": checkpoint is truncated or damaged");
  }
  const std::string& data_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

constexpr std::uint64_t kDropBytes = 8 * 22;

std::string read_all(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw IoError(path + (S_ISDIR(st.st_mode) ? ": is a folder, not a checkpoint file"
                                              : ": is not a regular file, not a checkpoint"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open checkpoint");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Checks magic, version and checksum; returns a reader placed after the version.
std::string verified_body(const std::string& path) {
  std::string data = read_all(path);
  if (data.size() < 8 + 8 + 8 || std::memcmp(data.data(), kMagic, 8) != 0) {
    throw IoError(path + ": not a rivulet checkpoint");
  }
  const std::string body = data.substr(0, data.size() - 8);
  std::uint64_t stored = 0;
  for (int b = 0; b < 8; ++b) {
    stored |= static_cast<std::uint64_t>(static_cast<unsigned char>(data[data.size() - 8 + b]))
              << (8 * b);
  }
  if (stored != fnv1a(body)) throw IoError(path + ": checkpoint is truncated or damaged");
  return body;
}

}  // namespace

void write_checkpoint(const std::string& path, const SimState& s, const std::string& hash) {
  Writer w;
  w.bytes().append(kMagic, 8);
  w.u64(kVersion);
  w.str(hash);
  w.i64(s.frame);
  w.u64(s.next_id);
  w.f64(s.rain_owed_m3);
  w.f64(s.condensation_owed_m3);
  w.u64(s.rain_index);
  w.u64(s.condensation_index);
  w.u64(s.budget.emitted_count);
  w.f64(s.budget.emitted_m3);
  w.f64(s.budget.evaporated_m3);
  w.f64(s.budget.removed_m3);
  w.i64(s.film_cols);
  w.i64(s.film_rows);
  w.u64(s.film_tiles.size() / 2);
  for (std::int32_t t : s.film_tiles) w.i64(t);
  for (const FilmLayer::Units u : s.film_texels) w.u32(u);
  w.u64(s.drops.size());
  for (const Droplet& d : s.drops) {
    w.u64(d.id);
    w.f64(d.x_m);
    w.f64(d.y_m);
    w.f64(d.vx_m_s);
    w.f64(d.vy_m_s);
    w.f64(d.volume_m3);
    w.f64(d.contact_angle_rad);
    w.f64(d.age_s);
    w.f64(d.off_pane_s);
    w.u64(d.moving ? 1 : 0);
    w.f64(d.steer_tan);
    w.f64(d.steer_travel_m);
    w.f64(d.bead_travel_m);
    w.f64(d.fed_m3);
    w.f64(d.took_m2);
    const ContactLine& c = d.shape;
    for (double v : {c.axis_x, c.axis_y, c.front, c.rear, c.half_width, c.corner_cot, c.noise})
      w.f64(v);
  }
  w.u64(fnv1a(w.bytes()));
  core::write_file_atomically(path, w.bytes());
}

std::string checkpoint_config_hash(const std::string& path) {
  const std::string body = verified_body(path);
  Reader r(body, path);
  r.u64();  // magic
  if (r.u64() != kVersion) throw IoError(path + ": unsupported checkpoint version");
  return r.str();
}

SimState read_checkpoint(const std::string& path, const std::string& expected_hash) {
  const std::string body = verified_body(path);
  Reader r(body, path);
  r.u64();
  if (r.u64() != kVersion) throw IoError(path + ": unsupported checkpoint version");
  const std::string hash = r.str();
  if (hash != expected_hash) {
    throw ValueError(path + ": checkpoint was made with config hash " + hash +
                     ", but this run's config hash is " + expected_hash +
                     " (resume with the same config)");
  }
  SimState s;
  s.frame = r.i64();
  s.next_id = r.u64();
  s.rain_owed_m3 = r.f64();
  s.condensation_owed_m3 = r.f64();
  s.rain_index = r.u64();
  s.condensation_index = r.u64();
  s.budget.emitted_count = r.u64();
  s.budget.emitted_m3 = r.f64();
  s.budget.evaporated_m3 = r.f64();
  s.budget.removed_m3 = r.f64();
  s.film_cols = static_cast<int>(r.i64());
  s.film_rows = static_cast<int>(r.i64());
  const std::size_t tiles = r.count(2 * 8 + 4 * FilmLayer::kTileTexels);
  s.film_tiles.resize(2 * tiles);
  for (std::int32_t& t : s.film_tiles) t = static_cast<std::int32_t>(r.i64());
  s.film_texels.resize(tiles * FilmLayer::kTileTexels);
  for (FilmLayer::Units& u : s.film_texels) u = r.u32();
  s.drops.resize(r.count(kDropBytes));
  for (Droplet& d : s.drops) {
    d.id = r.u64();
    d.x_m = r.f64();
    d.y_m = r.f64();
    d.vx_m_s = r.f64();
    d.vy_m_s = r.f64();
    d.volume_m3 = r.f64();
    d.contact_angle_rad = r.f64();
    d.age_s = r.f64();
    d.off_pane_s = r.f64();
    d.moving = r.u64() != 0;
    d.steer_tan = r.f64();
    d.steer_travel_m = r.f64();
    d.bead_travel_m = r.f64();
    d.fed_m3 = r.f64();
    d.took_m2 = r.f64();
    ContactLine& c = d.shape;
    for (double* v :
         {&c.axis_x, &c.axis_y, &c.front, &c.rear, &c.half_width, &c.corner_cot, &c.noise})
      *v = r.f64();
  }
  if (r.pos() != body.size()) throw IoError(path + ": checkpoint has trailing data");
  return s;
}

}  // namespace rivulet::sim
