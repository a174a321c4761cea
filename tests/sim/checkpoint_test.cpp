// Checkpoints: exact round trip, resume identical to an uninterrupted run, refusal of another
// config's checkpoint naming both hashes, damaged files rejected.
#include "rivulet/sim/checkpoint.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::sim {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("rivulet_sim_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

SimParams rainy() {
  SimParams p;
  p.pane = {0.2, 0.2, 75, DropsSide::Far, 0.005};
  p.rain.rate_mm_h = core::Animated(40.0);
  p.wind.vector_m_s = core::AnimatedVec2(0.5, 0.0);
  return p;
}

void expect_same(const SimState& a, const SimState& b) {
  ASSERT_EQ(a.drops.size(), b.drops.size());
  for (std::size_t i = 0; i < a.drops.size(); ++i) {
    EXPECT_EQ(a.drops[i].id, b.drops[i].id);
    EXPECT_EQ(a.drops[i].x_m, b.drops[i].x_m);
    EXPECT_EQ(a.drops[i].vy_m_s, b.drops[i].vy_m_s);
    EXPECT_EQ(a.drops[i].volume_m3, b.drops[i].volume_m3);
    EXPECT_EQ(a.drops[i].moving, b.drops[i].moving);
    EXPECT_EQ(a.drops[i].steer_tan, b.drops[i].steer_tan);
    EXPECT_EQ(a.drops[i].steer_travel_m, b.drops[i].steer_travel_m);
    EXPECT_EQ(a.drops[i].shape.front, b.drops[i].shape.front);
    EXPECT_EQ(a.drops[i].shape.rear, b.drops[i].shape.rear);
    EXPECT_EQ(a.drops[i].shape.half_width, b.drops[i].shape.half_width);
    EXPECT_EQ(a.drops[i].shape.corner_cot, b.drops[i].shape.corner_cot);
    EXPECT_EQ(a.drops[i].shape.noise, b.drops[i].shape.noise);
    EXPECT_EQ(a.drops[i].shape.axis_x, b.drops[i].shape.axis_x);
  }
  EXPECT_EQ(a.film_cols, b.film_cols);
  EXPECT_EQ(a.film_rows, b.film_rows);
  EXPECT_EQ(a.film_tiles, b.film_tiles);
  EXPECT_EQ(a.film_texels, b.film_texels);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.next_id, b.next_id);
  EXPECT_EQ(a.budget.emitted_m3, b.budget.emitted_m3);
  EXPECT_EQ(a.budget.evaporated_m3, b.budget.evaporated_m3);
  EXPECT_EQ(a.budget.removed_m3, b.budget.removed_m3);
  EXPECT_EQ(a.rain_owed_m3, b.rain_owed_m3);
}

TEST(Checkpoint, ResumeMatchesAnUninterruptedRunAndKeepsTheBudget) {
  Simulation whole(rainy());
  whole.advance_to(48);

  const std::string path = temp_path("mid.ckpt");
  Simulation first(rainy());
  first.advance_to(24);
  write_checkpoint(path, first.snapshot(), "00ff00ff00ff00ff");
  Simulation resumed(rainy());
  resumed.restore(read_checkpoint(path, "00ff00ff00ff00ff"));
  expect_same(resumed.snapshot(), first.snapshot());
  resumed.advance_to(48);
  expect_same(resumed.snapshot(), whole.snapshot());
  const FrameStats s = resumed.stats();
  EXPECT_NEAR(s.drops_m3 + s.film_m3 + s.budget.evaporated_m3 + s.budget.removed_m3,
              s.budget.emitted_m3, 1e-12 * s.budget.emitted_m3);
  std::remove(path.c_str());
}

TEST(Checkpoint, RefusesAnotherConfigNamingBothHashes) {
  const std::string path = temp_path("hash.ckpt");
  Simulation sim(rainy());
  sim.step_frame();
  write_checkpoint(path, sim.snapshot(), "1111222233334444");
  EXPECT_EQ(checkpoint_config_hash(path), "1111222233334444");
  try {
    read_checkpoint(path, "aaaabbbbccccdddd");
    FAIL() << "no error";
  } catch (const ValueError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("1111222233334444"));
    EXPECT_THAT(e.what(), testing::HasSubstr("aaaabbbbccccdddd"));
  }
  std::remove(path.c_str());
}

TEST(Checkpoint, TruncatedOrForeignFilesAreRejected) {
  const std::string path = temp_path("cut.ckpt");
  Simulation sim(rainy());
  sim.advance_to(5);
  write_checkpoint(path, sim.snapshot(), "h");
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  EXPECT_THROW(read_checkpoint(path, "h"), IoError);
  std::ofstream(path) << "hello, not a checkpoint";
  try {
    read_checkpoint(path, "h");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr(path));
  }
  std::remove(path.c_str());
  EXPECT_THROW(read_checkpoint(path, "h"), IoError);
}

TEST(Checkpoint, AFolderOrFifoIsNamedNotRead) {
  const std::string folder = temp_path("folder");
  std::filesystem::create_directories(folder);
  try {
    read_checkpoint(folder, "h");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), folder + ": is a folder, not a checkpoint file");
  }
  std::filesystem::remove_all(folder);
  EXPECT_THROW(checkpoint_config_hash("/dev/zero"), IoError);  // would read without end
}

// A count whose size in bytes wraps round 2^64 (found by the checkpoint fuzz target) passed the
// size check and asked std::vector for 2^61 items: std::length_error, not a message.
TEST(Checkpoint, ACountPastTheFileIsDamageEvenWhereItsSizeWrapsRound) {
  const std::string path = temp_path("wrap");
  Simulation sim(rainy());
  write_checkpoint(path, sim.snapshot(), "h");
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // magic, version, the hash "h" (length and byte), ten numbers, the film's texel columns and
  // rows: its tile count follows.
  const std::size_t film_count_at = 8 + 8 + 8 + 1 + 10 * 8 + 2 * 8;
  for (int b = 0; b < 8; ++b) bytes[film_count_at + b] = b == 7 ? '\x20' : '\0';  // 2^61
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a 64 of all but the checksum
  for (std::size_t i = 0; i + 8 < bytes.size(); ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= 1099511628211ull;
  }
  for (int b = 0; b < 8; ++b) bytes[bytes.size() - 8 + b] = static_cast<char>(hash >> (8 * b));
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_checkpoint(path, "h");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": checkpoint is truncated or damaged");
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rivulet::sim
