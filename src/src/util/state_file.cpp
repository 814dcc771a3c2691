#include "gcp_core/util/state_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>

namespace gcp::core {
namespace fs = std::filesystem;
namespace {
constexpr char kMagic[8] = {'G', 'C', 'P', 'S', 'T', 'A', 'T', 'E'};
constexpr std::size_t kHeader = 8 + 8 + 4 + 4 + 8;  // magic, kind, version, reserved, payload size
static_assert(kHeader % 8 == 0, "the checksum is taken in 8-byte words");
constexpr std::int64_t kMaxDim = 1 << 24;            // rows or columns of one stored matrix

std::string errnoText() { return std::strerror(errno); }

/// write(2) all of `n` bytes.
void writeAll(int fd, const char* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw StateFileError("writing " + path + " failed: " + errnoText() + " (disk full?)");
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

void fsyncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;  // best effort for folders on file systems that refuse it
  ::fsync(fd);
  ::close(fd);
}

std::string kindField(const std::string& kind) {
  std::string k = kind.substr(0, 8);
  k.resize(8, '\0');
  return k;
}
}  // namespace

std::uint64_t stateChecksum(const char* p, std::size_t n, std::uint64_t h) {
  constexpr std::uint64_t prime = 0x100000001b3ULL;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * prime;
    h ^= h >> 29;
  }
  for (; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * prime;
  return h;
}

void StateWriter::str(const std::string& s) {
  pod(static_cast<std::int64_t>(s.size()));
  bytes(s.data(), s.size());
}

void StateWriter::matrix(Eigen::Index rows, Eigen::Index cols, const float* data) {
  pod(static_cast<std::int64_t>(rows));
  pod(static_cast<std::int64_t>(cols));
  bytes(data, sizeof(float) * static_cast<std::size_t>(rows * cols));
}

void StateReader::need(std::size_t n, const std::string& what) const {
  if (n > left())
    fail("ends inside " + what + " (" + std::to_string(n) + " bytes needed, " + std::to_string(left()) + " left): truncated");
}

void StateReader::fail(const std::string& problem) const { throw StateFileError(origin_ + ": " + problem); }

void StateReader::bytes(void* p, std::size_t n, const std::string& what) {
  need(n, what);
  std::memcpy(p, data_.data() + pos_, n);
  pos_ += n;
}

std::int64_t StateReader::count(const std::string& what, std::int64_t max) {
  const auto n = pod<std::int64_t>(what);
  if (n < 0 || n > max) fail(what + " is " + std::to_string(n) + ", outside [0, " + std::to_string(max) + "]: corrupt");
  return n;
}

std::string StateReader::str(const std::string& what) {
  const auto n = count(what, static_cast<std::int64_t>(left()));
  std::string s(static_cast<std::size_t>(n), '\0');
  bytes(s.data(), s.size(), what);
  return s;
}

Matrix StateReader::matrix(const std::string& what) {
  const auto r = count(what, kMaxDim), c = count(what, kMaxDim);
  if (r * c > static_cast<std::int64_t>(left() / sizeof(float)))
    fail(what + " claims " + std::to_string(r) + "x" + std::to_string(c) + " floats, more than the " +
         std::to_string(left()) + " bytes left: corrupt or truncated");
  Matrix m(r, c);
  bytes(m.data(), sizeof(float) * static_cast<std::size_t>(m.size()), what);
  return m;
}

void StateReader::matrixInto(Matrix& m, const std::string& what) {
  const auto r = pod<std::int64_t>(what), c = pod<std::int64_t>(what);
  if (r != m.rows() || c != m.cols())
    fail(what + " is " + std::to_string(r) + "x" + std::to_string(c) + ", the run's configuration builds " +
         std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + ": a checkpoint of another agent, environment or network size?");
  bytes(m.data(), sizeof(float) * static_cast<std::size_t>(m.size()), what);
}

void StateReader::vectorInto(Vector& v, const std::string& what) {
  Matrix m(v.size(), 1);
  matrixInto(m, what);
  v = m.col(0);
}

void StateReader::expectEnd() const {
  if (left() != 0) fail(std::to_string(left()) + " bytes left after the last field: written by another version?");
}

void writeStateFile(const std::string& path, const std::string& kind, std::uint32_t version, const std::string& payload) {
  std::string head(kMagic, sizeof kMagic);
  head += kindField(kind);
  const std::uint32_t reserved = 0;
  const std::uint64_t size = payload.size();
  head.append(reinterpret_cast<const char*>(&version), 4);
  head.append(reinterpret_cast<const char*>(&reserved), 4);
  head.append(reinterpret_cast<const char*>(&size), 8);
  const std::uint64_t sum = stateChecksum(payload.data(), payload.size(), stateChecksum(head.data(), head.size()));
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw StateFileError("cannot write " + tmp + ": " + errnoText());
  try {
    writeAll(fd, head.data(), head.size(), tmp);
    writeAll(fd, payload.data(), payload.size(), tmp);
    writeAll(fd, reinterpret_cast<const char*>(&sum), sizeof sum, tmp);
    if (::fsync(fd) != 0) throw StateFileError("fsync of " + tmp + " failed: " + errnoText());
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  std::error_code ec;
  if (fs::exists(path)) fs::rename(path, path + ".prev", ec);  // the previous good one is kept
  fs::rename(tmp, path);
  const fs::path dir = fs::path(path).parent_path();
  fsyncPath(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
}

bool isStateFile(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  char m[8] = {};
  is.read(m, 8);
  return is && std::memcmp(m, kMagic, 8) == 0;
}

StateReader readStateFile(const std::string& path, const std::string& kind, std::uint32_t version) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw StateFileError("cannot read " + path + ": " + ec.message());
  if (size < kHeader + 8) throw StateFileError(path + ": " + std::to_string(size) + " bytes, shorter than a state file's header: truncated");
  std::ifstream is(path, std::ios::binary);
  std::string all(size, '\0');
  is.read(all.data(), static_cast<std::streamsize>(size));
  if (!is) throw StateFileError("cannot read " + path);
  if (std::memcmp(all.data(), kMagic, 8) != 0) throw StateFileError(path + " is not a gcp state file (no GCPSTATE header)");
  if (all.compare(8, 8, kindField(kind)) != 0)
    throw StateFileError(path + " holds a '" + std::string(all.c_str() + 8, strnlen(all.c_str() + 8, 8)) + "' state, not '" + kind + "'");
  std::uint32_t v;
  std::uint64_t payload;
  std::memcpy(&v, all.data() + 16, 4);
  std::memcpy(&payload, all.data() + 24, 8);
  if (v != version)
    throw StateFileError(path + " is format version " + std::to_string(v) + "; this build reads version " + std::to_string(version));
  if (payload != size - kHeader - 8)
    throw StateFileError(path + ": the header promises " + std::to_string(payload) + " payload bytes, the file holds " +
                         std::to_string(size - kHeader - 8) + ": truncated or corrupt");
  std::uint64_t stored;
  std::memcpy(&stored, all.data() + size - 8, 8);
  // one pass over header and payload gives what the writer's header-then-payload passes gave (kHeader % 8 == 0)
  if (stateChecksum(all.data(), size - 8) != stored) throw StateFileError(path + ": checksum mismatch: the file is corrupt");
  return StateReader(all.substr(kHeader, payload), path);
}

}  // namespace gcp::core
