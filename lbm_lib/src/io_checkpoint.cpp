#include "lbm/io/checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "lbm/io/atomic_file.hpp"

namespace lbm::io {

namespace {

constexpr char kMagic[8] = {'B', 'P', 'L', 'B', 'M', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = 2;

struct RawHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t q;
  std::uint32_t real_size;
  std::uint32_t reserved;
  char lattice[16];
  std::int64_t global_size[3];
  std::int64_t step;
  double units[4];
  double origin[3];
  std::uint64_t payload_checksum;
  std::uint64_t header_checksum;
  std::uint64_t reserved_tail[2];
};
static_assert(sizeof(RawHeader) == kCheckpointHeaderBytes, "checkpoint header must be 160 bytes");

// splitmix64 finaliser (Steele, Lea & Flood 2014).
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// One term of the position-keyed checksum (see checkpoint.hpp).
std::uint64_t keyed(std::uint64_t bits, std::uint64_t position) {
  return mix(bits ^ mix(position));
}

template <typename T>
std::uint64_t bits_of(T value) {
  if constexpr (sizeof(T) == 8) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, 8);
    return bits;
  } else {
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    return bits;
  }
}

std::uint64_t header_checksum(const RawHeader& h) {
  constexpr int n_words = offsetof(RawHeader, header_checksum) / 8;  // everything before it
  std::uint64_t words[n_words];
  std::memcpy(words, &h, sizeof words);
  std::uint64_t sum = 0;
  for (int i = 0; i < n_words; ++i) sum += keyed(words[i], std::uint64_t(i));
  return sum;
}

std::int64_t cells_of(const std::array<int, 3>& n) {
  return std::int64_t(n[0]) * std::int64_t(n[1]) * std::int64_t(n[2]);
}

std::int64_t payload_bytes(const CheckpointHeader& h) {
  return std::int64_t(h.q) * cells_of(h.global_size) * h.real_size;
}

// Global position (for the checksum) of population q at owned cell (i, j, k) of `box`.
struct GlobalIndex {
  std::array<int, 3> n;
  std::uint64_t operator()(int q, const Box& box, int i, int j, int k) const {
    const std::uint64_t x = box.lo[0] + i, y = box.lo[1] + j, z = box.lo[2] + k;
    return std::uint64_t(q) * std::uint64_t(cells_of(n)) + x + n[0] * (y + n[1] * z);
  }
};

// Packs population q of the block over `box` into a contiguous buffer (box order), stateless
// cells as 0, and returns the checksum of the packed values.
template <typename T>
std::uint64_t pack(const PopulationView<const T>& view, const Box& box, const GlobalIndex& global,
                   int q, T* buffer) {
  std::uint64_t sum = 0;
  std::size_t b = 0;
  for (int k = 0; k < mpi::extent(box, 2); ++k)
    for (int j = 0; j < mpi::extent(box, 1); ++j) {
      const std::int64_t row = j * view.stride_y + k * view.stride_z;
      const T* f = view.first[q] + row;
      const std::uint8_t* flags = view.flags ? view.flags + row : nullptr;
      for (int i = 0; i < mpi::extent(box, 0); ++i, ++b) {
        buffer[b] = flags && flags[i] == view.stateless ? T(0) : f[i];
        sum += keyed(bits_of(buffer[b]), global(q, box, i, j, k));
      }
    }
  return sum;
}

// Unpacks a buffer filled by pack() into population q of the block; returns its checksum.
template <typename T>
std::uint64_t unpack(const PopulationView<T>& view, const Box& box, const GlobalIndex& global,
                     int q, const T* buffer) {
  std::uint64_t sum = 0;
  std::size_t b = 0;
  for (int k = 0; k < mpi::extent(box, 2); ++k)
    for (int j = 0; j < mpi::extent(box, 1); ++j) {
      T* f = view.first[q] + j * view.stride_y + k * view.stride_z;
      for (int i = 0; i < mpi::extent(box, 0); ++i, ++b) {
        f[i] = buffer[b];
        sum += keyed(bits_of(buffer[b]), global(q, box, i, j, k));
      }
    }
  return sum;
}

// The checkpoint file as each rank sees it: one rank uses stdio, several use MPI-IO with a
// subarray view of the rank's box. Errors are recorded (first one kept), never thrown inside
// a collective sequence, so every rank reaches the same collective calls.
class CheckpointFile {
 public:
  CheckpointFile(const mpi::Communicator& comm, const std::string& path, bool write)
      : comm_(comm), path_(path), write_(write) {
#ifdef LBM_WITH_MPI
    if (!comm.serial()) {
      const int mode = write ? (MPI_MODE_WRONLY | MPI_MODE_CREATE) : MPI_MODE_RDONLY;
      if (write && comm.rank() == 0) std::remove(path.c_str());  // no stale tail
      comm.barrier();
      const int status = MPI_File_open(comm.handle(), path.c_str(), mode, MPI_INFO_NULL, &file_);
      if (status != MPI_SUCCESS) fail_mpi(write ? "cannot create" : "cannot open", status);
      opened_ = error_.empty();
      return;
    }
#endif
    stream_ = std::fopen(path.c_str(), write ? "wb" : "rb");
    if (!stream_) fail(write ? "cannot create" : "cannot open");
    opened_ = stream_ != nullptr;
  }

  ~CheckpointFile() {
    close();
  }

  const std::string& error() const {
    return error_;
  }
  bool opened() const {
    return opened_;
  }

  std::int64_t size() {
#ifdef LBM_WITH_MPI
    if (!comm_.serial()) {
      MPI_Offset bytes = 0;
      const int status = MPI_File_get_size(file_, &bytes);
      if (status != MPI_SUCCESS) fail_mpi("cannot get the size of", status);
      return bytes;
    }
#endif
    if (std::fseek(stream_, 0, SEEK_END) != 0) fail("cannot seek in");
    return std::ftell(stream_);
  }

  // Rank 0 writes the header; every rank reads it.
  void write_header(const RawHeader& h) {
    transfer_header(const_cast<RawHeader*>(&h), true);
  }
  void read_header(RawHeader& h) {
    transfer_header(&h, false);
  }

  // Population q of this rank's box, contiguous in `buffer`.
  template <typename T>
  void transfer_box(int q, const std::array<int, 3>& global, const Box& box, T* buffer,
                    bool write) {
    const std::int64_t offset = kCheckpointHeaderBytes + q * cells_of(global) * sizeof(T);
#ifdef LBM_WITH_MPI
    if (!comm_.serial()) {
      const MPI_Datatype type = sizeof(T) == 8 ? MPI_DOUBLE : MPI_FLOAT;
      // MPI subarrays are C order: z slowest, x fastest.
      int sizes[3] = {global[2], global[1], global[0]};
      int subsizes[3] = {mpi::extent(box, 2), mpi::extent(box, 1), mpi::extent(box, 0)};
      int starts[3] = {int(box.lo[2]), int(box.lo[1]), int(box.lo[0])};
      MPI_Datatype view;
      MPI_Type_create_subarray(3, sizes, subsizes, starts, MPI_ORDER_C, type, &view);
      MPI_Type_commit(&view);
      int status = MPI_File_set_view(file_, offset, type, view, "native", MPI_INFO_NULL);
      if (status == MPI_SUCCESS)
        status = write ? MPI_File_write_all(file_, buffer, int(mpi::cell_count(box)), type,
                                            MPI_STATUS_IGNORE)
                       : MPI_File_read_all(file_, buffer, int(mpi::cell_count(box)), type,
                                           MPI_STATUS_IGNORE);
      MPI_Type_free(&view);
      if (status != MPI_SUCCESS) fail_mpi(write ? "cannot write" : "cannot read", status);
      return;
    }
#endif
    (void)global;
    if (!error_.empty()) return;
    const std::size_t n =
        std::size_t(mpi::cell_count(box));  // one rank: its box is the whole lattice
    if (std::fseek(stream_, long(offset), SEEK_SET) != 0 ||
        (write ? std::fwrite(buffer, sizeof(T), n, stream_)
               : std::fread(buffer, sizeof(T), n, stream_)) != n)
      fail(write ? "cannot write" : "cannot read");
  }

  // Flushes to disk and closes (collective with MPI).
  void close() {
    if (!opened_) return;
    opened_ = false;
#ifdef LBM_WITH_MPI
    if (!comm_.serial()) {
      const int synced = write_ ? MPI_File_sync(file_) : MPI_SUCCESS;
      const int closed = MPI_File_close(&file_);
      if (synced != MPI_SUCCESS) fail_mpi("cannot flush", synced);
      if (closed != MPI_SUCCESS) fail_mpi("cannot close", closed);
      return;
    }
#endif
    const bool flushed = !write_ || (std::fflush(stream_) == 0 && ::fsync(fileno(stream_)) == 0);
    if (std::fclose(stream_) != 0 || !flushed) fail("cannot flush");
  }

 private:
  void transfer_header(RawHeader* h, bool write) {
#ifdef LBM_WITH_MPI
    if (!comm_.serial()) {
      int status = MPI_File_set_view(file_, 0, MPI_BYTE, MPI_BYTE, "native", MPI_INFO_NULL);
      if (status == MPI_SUCCESS && write && comm_.rank() == 0)
        status = MPI_File_write_at(file_, 0, h, sizeof *h, MPI_BYTE, MPI_STATUS_IGNORE);
      if (status == MPI_SUCCESS && !write)
        status = MPI_File_read_at_all(file_, 0, h, sizeof *h, MPI_BYTE, MPI_STATUS_IGNORE);
      if (status != MPI_SUCCESS)
        fail_mpi(write ? "cannot write the header of" : "cannot read", status);
      return;
    }
#endif
    if (!error_.empty()) return;
    if (std::fseek(stream_, 0, SEEK_SET) != 0 ||
        (write ? std::fwrite(h, sizeof *h, 1, stream_) : std::fread(h, sizeof *h, 1, stream_)) != 1)
      fail(write ? "cannot write the header of" : "cannot read");
  }

  void fail(const std::string& action) {
    fail(action, errno ? std::strerror(errno) : "I/O error");
  }
  void fail(const std::string& action, const std::string& reason) {
    if (error_.empty()) error_ = action + " checkpoint '" + path_ + "': " + reason;
  }
#ifdef LBM_WITH_MPI
  void fail_mpi(const std::string& action, int status) {
    char reason[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(status, reason, &length);
    fail(action, std::string(reason, length));
  }
#endif

  mpi::Communicator comm_;
  std::string path_;
  bool write_;
  std::string error_;
  bool opened_ = false;
  std::FILE* stream_ = nullptr;
#ifdef LBM_WITH_MPI
  MPI_File file_ = MPI_FILE_NULL;
#endif
};

RawHeader encode(const CheckpointHeader& h) {
  RawHeader raw{};
  std::memcpy(raw.magic, kMagic, sizeof kMagic);
  raw.version = kVersion;
  raw.q = std::uint32_t(h.q);
  raw.real_size = std::uint32_t(h.real_size);
  std::strncpy(raw.lattice, h.lattice.c_str(), sizeof raw.lattice - 1);
  for (int a = 0; a < 3; ++a) raw.global_size[a] = h.global_size[a];
  raw.step = h.step;
  const double units[4] = {h.units.dx, h.units.dt, h.units.rho, h.units.tau};
  std::memcpy(raw.units, units, sizeof units);
  for (int a = 0; a < 3; ++a) raw.origin[a] = h.units.origin[a];
  return raw;
}

CheckpointHeader decode(const RawHeader& raw) {
  CheckpointHeader h;
  h.lattice.assign(raw.lattice, strnlen(raw.lattice, sizeof raw.lattice));
  h.q = int(raw.q);
  h.real_size = int(raw.real_size);
  for (int a = 0; a < 3; ++a) h.global_size[a] = int(raw.global_size[a]);
  h.step = raw.step;
  h.units = {raw.units[0],
             raw.units[1],
             raw.units[2],
             raw.units[3],
             {raw.origin[0], raw.origin[1], raw.origin[2]}};
  return h;
}

std::string size_text(const std::array<int, 3>& n) {
  return std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]);
}

// Why the stored header cannot restart this run ("" if it can).
std::string mismatch(const std::string& path, const RawHeader& raw, std::int64_t file_bytes,
                     const CheckpointHeader& expected) {
  const std::string where = "checkpoint '" + path + "' ";
  if (std::memcmp(raw.magic, kMagic, sizeof kMagic) != 0)
    return where + "is not an lbm_lib checkpoint (bad magic number)";
  if (raw.header_checksum != header_checksum(raw))
    return where + "has a corrupted header (header checksum mismatch)";
  if (raw.version != kVersion)
    return where + "has format version " + std::to_string(raw.version) +
           "; this build reads version " + std::to_string(kVersion);
  const CheckpointHeader stored = decode(raw);
  const std::string run = "; this run uses ";
  if (stored.lattice != expected.lattice || stored.q != expected.q)
    return where + "holds lattice " + stored.lattice + " (Q = " + std::to_string(stored.q) + ")" +
           run + expected.lattice + " (Q = " + std::to_string(expected.q) + ")";
  if (stored.real_size != expected.real_size)
    return where + "holds " + std::to_string(stored.real_size) + "-byte reals" + run +
           std::to_string(expected.real_size) + "-byte reals";
  if (stored.global_size != expected.global_size)
    return where + "holds a " + size_text(stored.global_size) + " lattice" + run +
           size_text(expected.global_size);
  if (!stored.units.same_scales(expected.units))
    return where + "was written with other units (dx, dt, rho, tau)" + run +
           "different ones; convert the run explicitly instead of restarting";
  if (stored.units.origin != expected.units.origin) {
    const auto point = [](const std::array<double, 3>& x) {
      char text[96];
      std::snprintf(text, sizeof text, "(%g, %g, %g)", x[0], x[1], x[2]);
      return std::string(text);
    };
    return where + "holds a lattice whose lower corner is at " + point(stored.units.origin) + run +
           "one at " + point(expected.units.origin) +
           " (another box or extent): restart on the lattice it was written on";
  }
  const std::int64_t needed = std::int64_t(kCheckpointHeaderBytes) + payload_bytes(stored);
  if (file_bytes != needed)
    return where + (file_bytes < needed ? "is truncated: " : "has trailing data: ") +
           std::to_string(file_bytes) + " bytes, the header requires " + std::to_string(needed);
  return "";
}

template <typename T>
void check_header(const mpi::Communicator& comm, const mpi::Decomposition& decomposition,
                  const CheckpointHeader& h, const char* function) {
  const std::string where = std::string(function) + ": ";
  if (decomposition.ranks() != comm.size())
    throw std::invalid_argument(where + "decomposition has " +
                                std::to_string(decomposition.ranks()) + " blocks for " +
                                std::to_string(comm.size()) + " ranks");
  if (h.global_size != decomposition.global_size())
    throw std::invalid_argument(where + "header global size " + size_text(h.global_size) +
                                " differs from the decomposition's " +
                                size_text(decomposition.global_size()));
  if (h.q < 1 || h.real_size != int(sizeof(T)))
    throw std::invalid_argument(where + "header needs q >= 1 (is " + std::to_string(h.q) +
                                ") and real_size = " + std::to_string(sizeof(T)) + " (is " +
                                std::to_string(h.real_size) + ")");
  if (h.lattice.empty() || h.lattice.size() > 15)
    throw std::invalid_argument(where + "lattice name '" + h.lattice +
                                "' must have 1 to 15 characters");
}

}  // namespace

template <typename T>
void write_checkpoint(const mpi::Communicator& comm, const std::string& path,
                      const mpi::Decomposition& decomposition, const CheckpointHeader& header,
                      PopulationView<const T> populations) {
  check_header<T>(comm, decomposition, header, "write_checkpoint");
  const std::string temporary = path + ".tmp";
  const Box box = decomposition.box(comm.rank());
  const GlobalIndex global{header.global_size};
  std::uint64_t checksum = 0;
  std::string error;
  {
    CheckpointFile file(comm, temporary, true);
    comm.throw_if_any_failed(file.error());
    std::vector<T> buffer(std::size_t(mpi::cell_count(box)));
    for (int q = 0; q < header.q; ++q) {
      checksum += pack(populations, box, global, q, buffer.data());
      file.transfer_box(q, header.global_size, box, buffer.data(), true);
    }
    RawHeader raw = encode(header);
    raw.payload_checksum = comm.sum_wrapping(checksum);
    raw.header_checksum = header_checksum(raw);
    file.write_header(raw);
    file.close();
    error = file.error();
  }
  comm.throw_if_any_failed(error);
  if (comm.rank() == 0) {
    try {
      rename_file(temporary, path);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  comm.throw_if_any_failed(error);
}

template <typename T>
CheckpointHeader read_checkpoint(const mpi::Communicator& comm, const std::string& path,
                                 const mpi::Decomposition& decomposition,
                                 const CheckpointHeader& expected, PopulationView<T> populations) {
  check_header<T>(comm, decomposition, expected, "read_checkpoint");
  CheckpointFile file(comm, path, false);
  comm.throw_if_any_failed(file.error());
  const std::int64_t bytes = file.size();
  RawHeader raw{};
  if (bytes < std::int64_t(kCheckpointHeaderBytes)) {
    comm.throw_if_any_failed("checkpoint '" + path + "' is truncated: " + std::to_string(bytes) +
                             " bytes, shorter than its header");
  }
  file.read_header(raw);
  comm.throw_if_any_failed(file.error());
  comm.throw_if_any_failed(mismatch(path, raw, bytes, expected));

  const Box box = decomposition.box(comm.rank());
  const GlobalIndex global{expected.global_size};
  std::vector<T> buffer(std::size_t(mpi::cell_count(box)));
  std::uint64_t checksum = 0;
  for (int q = 0; q < expected.q; ++q) {
    file.transfer_box(q, expected.global_size, box, buffer.data(), false);
    checksum += unpack(populations, box, global, q, buffer.data());
  }
  file.close();
  comm.throw_if_any_failed(file.error());
  const std::uint64_t total = comm.sum_wrapping(checksum);
  if (total != raw.payload_checksum) {
    char hex[64];
    std::snprintf(hex, sizeof hex, "stored %016llx, computed %016llx",
                  static_cast<unsigned long long>(raw.payload_checksum),
                  static_cast<unsigned long long>(total));
    comm.throw_if_any_failed("checkpoint '" + path +
                             "' is corrupted: population checksum mismatch (" + hex + ")");
  }
  return decode(raw);
}

template void write_checkpoint<double>(const mpi::Communicator&, const std::string&,
                                       const mpi::Decomposition&, const CheckpointHeader&,
                                       PopulationView<const double>);
template void write_checkpoint<float>(const mpi::Communicator&, const std::string&,
                                      const mpi::Decomposition&, const CheckpointHeader&,
                                      PopulationView<const float>);
template CheckpointHeader read_checkpoint<double>(const mpi::Communicator&, const std::string&,
                                                  const mpi::Decomposition&,
                                                  const CheckpointHeader&, PopulationView<double>);
template CheckpointHeader read_checkpoint<float>(const mpi::Communicator&, const std::string&,
                                                 const mpi::Decomposition&, const CheckpointHeader&,
                                                 PopulationView<float>);

}  // namespace lbm::io
