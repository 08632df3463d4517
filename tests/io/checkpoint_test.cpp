// Checkpoints: round trip across rank counts, and clear errors for damaged or foreign files.
// Runs on 1 process and under mpirun (2, 4 ranks with uneven cuts).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "../mpi/test_cuts.hpp"
#include "lbm/io/checkpoint.hpp"

namespace {

using lbm::Box;
using lbm::io::CheckpointHeader;
using lbm::io::PopulationView;
using lbm::mpi::Communicator;
using lbm::mpi::Decomposition;

constexpr int kQ = 19;
const std::array<int, 3> kSize{13, 10, 7};

// Distinct values, exact in float and double (sums of powers of two).
template <typename T>
T population(int q, int x, int y, int z) {
  return T(q / 4.0 + x / 1024.0 + y / 64.0 + z / 8.0);
}

// Populations of one box with one ghost layer, as a block stores them.
template <typename T>
struct Populations {
  Box box;
  std::int64_t sy, sz, sq;
  std::vector<T> data;
  explicit Populations(const Box& b) : box(b) {
    sy = lbm::mpi::extent(b, 0) + 2, sz = sy * (lbm::mpi::extent(b, 1) + 2),
    sq = sz * (lbm::mpi::extent(b, 2) + 2);
    data.assign(std::size_t(sq) * kQ, T(-7));
  }
  std::int64_t first() const { return 1 + sy + sz; }
  T& at(int q, int i, int j, int k) { return data[first() + q * sq + i + j * sy + k * sz]; }
  void fill() {
    for (int q = 0; q < kQ; ++q)
      for (int k = 0; k < lbm::mpi::extent(box, 2); ++k)
        for (int j = 0; j < lbm::mpi::extent(box, 1); ++j)
          for (int i = 0; i < lbm::mpi::extent(box, 0); ++i)
            at(q, i, j, k) = population<T>(q, box.lo[0] + i, box.lo[1] + j, box.lo[2] + k);
  }
  // Number of owned values that differ from the expected ones.
  long mismatches() {
    long bad = 0;
    for (int q = 0; q < kQ; ++q)
      for (int k = 0; k < lbm::mpi::extent(box, 2); ++k)
        for (int j = 0; j < lbm::mpi::extent(box, 1); ++j)
          for (int i = 0; i < lbm::mpi::extent(box, 0); ++i)
            bad += at(q, i, j, k) != population<T>(q, box.lo[0] + i, box.lo[1] + j, box.lo[2] + k);
    return bad;
  }
  template <class U, class Data>
  PopulationView<U> view(Data& values) const {
    PopulationView<U> v;
    for (int q = 0; q < kQ; ++q) v.first[q] = values.data() + first() + q * sq;
    v.stride_y = sy;
    v.stride_z = sz;
    return v;
  }
  PopulationView<const T> read_view() const { return view<const T>(data); }
  PopulationView<T> write_view() { return view<T>(data); }
};

template <typename T>
CheckpointHeader header(long step = 0) {
  CheckpointHeader h;
  h.lattice = "D3Q19";
  h.q = kQ;
  h.real_size = sizeof(T);
  h.global_size = kSize;
  h.step = step;
  h.units = {1e-4, 1e-5, 1000.0, 0.8};
  return h;
}

std::string file_name(const Communicator& comm, const std::string& name) {
  return "checkpoint_test_" + name + "_np" + std::to_string(comm.size()) + ".bin";
}

template <typename T>
void write_on(const Communicator& comm, const Decomposition& d, const std::string& path) {
  Populations<T> f(d.box(comm.rank()));
  f.fill();
  lbm::io::write_checkpoint<T>(comm, path, d, header<T>(1234), f.read_view());
}

template <typename T>
void round_trip() {
  const Communicator world;
  const Decomposition parallel = bplbm::uneven_decomposition(kSize, world.size(), {});
  const Decomposition serial = bplbm::uneven_decomposition(kSize, 1, {});
  const std::string path = file_name(world, sizeof(T) == 8 ? "double" : "float");
  // Written on all ranks, read on rank 0 alone and back on all ranks.
  write_on<T>(world, parallel, path);
  if (world.rank() == 0) {
    Populations<T> f(serial.box(0));
    const auto stored = lbm::io::read_checkpoint<T>(Communicator::self(), path, serial, header<T>(),
                                                    f.write_view());
    EXPECT_EQ(stored.step, 1234);
    EXPECT_EQ(f.mismatches(), 0);
    // Ghost cells are not touched.
    EXPECT_EQ(f.data[0], T(-7));
  }
  world.barrier();
  Populations<T> g(parallel.box(world.rank()));
  lbm::io::read_checkpoint<T>(world, path, parallel, header<T>(), g.write_view());
  EXPECT_EQ(g.mismatches(), 0);
  // Written on rank 0 alone, read on all ranks.
  const std::string serial_path = file_name(world, "serial");
  if (world.rank() == 0) write_on<T>(Communicator::self(), serial, serial_path);
  world.barrier();
  Populations<T> h(parallel.box(world.rank()));
  lbm::io::read_checkpoint<T>(world, serial_path, parallel, header<T>(), h.write_view());
  EXPECT_EQ(h.mismatches(), 0);
}

TEST(Checkpoint, RoundTripAcrossRankCountsDouble) {
  round_trip<double>();
}
TEST(Checkpoint, RoundTripAcrossRankCountsFloat) {
  round_trip<float>();
}

// Reading `path` on all ranks throws std::runtime_error containing every part of `expected`.
void expect_read_error(const std::string& path, const CheckpointHeader& expected_header,
                       const std::vector<std::string>& message_parts) {
  const Communicator world;
  const Decomposition d = bplbm::uneven_decomposition(kSize, world.size(), {});
  Populations<double> f(d.box(world.rank()));
  try {
    lbm::io::read_checkpoint<double>(world, path, d, expected_header, f.write_view());
    ADD_FAILURE() << "no error reading " << path;
  } catch (const std::runtime_error& e) {
    for (const auto& part : message_parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << e.what() << "' lacks '" << part << "'";
  }
}

// Writes a valid checkpoint, lets rank 0 damage it, and expects the read to fail.
void damaged(const std::string& name, const std::function<void(const std::string&)>& damage,
             const std::vector<std::string>& message_parts) {
  const Communicator world;
  const std::string path = file_name(world, name);
  write_on<double>(world, bplbm::uneven_decomposition(kSize, world.size(), {}), path);
  if (world.rank() == 0) damage(path);
  world.barrier();
  auto parts = message_parts;
  parts.push_back(path);
  expect_read_error(path, header<double>(), parts);
}

void flip_byte(const std::string& path, long offset) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekg(offset);
  const char byte = char(file.get() ^ 0x10);
  file.seekp(offset);
  file.put(byte);
}

const long kPayloadBytes = long(kQ) * kSize[0] * kSize[1] * kSize[2] * 8;

TEST(Checkpoint, CorruptedPopulationIsDetected) {
  damaged("corrupt_payload", [](const std::string& p) { flip_byte(p, lbm::io::kCheckpointHeaderBytes + kPayloadBytes / 3); },
          {"corrupted", "checksum"});
}

TEST(Checkpoint, CorruptedHeaderIsDetected) {
  damaged("corrupt_header", [](const std::string& p) { flip_byte(p, 66); },  // in the step
          {"corrupted header"});
}

TEST(Checkpoint, TruncatedFileIsDetected) {
  const long cut = lbm::io::kCheckpointHeaderBytes + 999;
  damaged("truncated", [cut](const std::string& p) { ASSERT_EQ(::truncate(p.c_str(), cut), 0); },
          {"truncated", std::to_string(cut) + " bytes"});
  damaged("truncated_header", [](const std::string& p) { ASSERT_EQ(::truncate(p.c_str(), 60), 0); },
          {"truncated"});
}

TEST(Checkpoint, ForeignFileIsRejected) {
  damaged("foreign", [](const std::string& p) { std::ofstream(p) << std::string(4096, 'x'); },
          {"not an lbm_lib checkpoint"});
}

TEST(Checkpoint, MissingFileIsAClearError) {
  expect_read_error("checkpoint_test_no_such_file.bin", header<double>(),
                    {"cannot open", "checkpoint_test_no_such_file.bin"});
}

TEST(Checkpoint, MismatchedRunIsRejected) {
  const Communicator world;
  const std::string path = file_name(world, "mismatch");
  write_on<double>(world, bplbm::uneven_decomposition(kSize, world.size(), {}), path);
  CheckpointHeader other_lattice = header<double>();
  other_lattice.lattice = "D3Q27", other_lattice.q = 27;
  expect_read_error(path, other_lattice, {"D3Q19", "D3Q27"});
  CheckpointHeader other_units = header<double>();
  other_units.units.tau = 0.9;
  expect_read_error(path, other_units, {"units"});
  // The same lattice elsewhere (a shifted box or extent).
  CheckpointHeader moved = header<double>();
  moved.units.origin = {0.0, 2.5e-4, 0.0};
  expect_read_error(path, moved, {"lower corner is at (0, 0, 0)", "one at (0, 0.00025, 0)"});
  // A lattice of another size: its decomposition has the other size too.
  CheckpointHeader other_size = header<double>();
  other_size.global_size = {13, 10, 8};
  const Decomposition d = bplbm::uneven_decomposition(other_size.global_size, world.size(), {});
  Populations<double> f(d.box(world.rank()));
  try {
    lbm::io::read_checkpoint<double>(world, path, d, other_size, f.write_view());
    ADD_FAILURE() << "no error for another lattice size";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("13x10x7"), std::string::npos) << e.what();
  }
  // A float run cannot read a double checkpoint.
  Populations<float> single(bplbm::uneven_decomposition(kSize, world.size(), {}).box(world.rank()));
  try {
    lbm::io::read_checkpoint<float>(world, path,
                                    bplbm::uneven_decomposition(kSize, world.size(), {}),
                                    header<float>(), single.write_view());
    ADD_FAILURE() << "no error for float vs double";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("8-byte reals"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, UnwritablePathIsAClearError) {
  const Communicator world;
  const Decomposition d = bplbm::uneven_decomposition(kSize, world.size(), {});
  const std::string path = "checkpoint_no_such_directory/state.bin";
  try {
    write_on<double>(world, d, path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
