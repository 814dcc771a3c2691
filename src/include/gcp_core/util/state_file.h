#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include "gcp_core/util/types.h"

namespace gcp::core {

/// A damaged, truncated or mismatched state file (checkpoint.bin, best.bin, resume.bin); the message names the file.
class StateFileError : public UsageError {
 public:
  using UsageError::UsageError;
};

/// The payload of a state file being built: fixed-size values as stored in memory (x86-64, little-endian),
/// strings and float matrices with their shapes in front.
class StateWriter {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  void bytes(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  void str(const std::string& s);
  /// rows, cols (int64), then the floats column by column.
  void matrix(const Matrix& m) { matrix(m.rows(), m.cols(), m.data()); }
  void matrix(const Eigen::Map<const Matrix>& m) { matrix(m.rows(), m.cols(), m.data()); }
  void vector(const Vector& v) { matrix(m(v)); }
  const std::string& data() const { return buf_; }

 private:
  void matrix(Eigen::Index rows, Eigen::Index cols, const float* data);
  static Matrix m(const Vector& v) { return v; }
  std::string buf_;
};

/// Reads a payload written by StateWriter. Every size is checked against what is left before anything is allocated;
/// a read past the end or a shape that does not fit throws StateFileError naming `origin`.
class StateReader {
 public:
  StateReader(std::string data, std::string origin) : data_(std::move(data)), origin_(std::move(origin)) {}
  template <class T>
  T pod(const std::string& what) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    need(sizeof v, what);
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void bytes(void* p, std::size_t n, const std::string& what);
  std::string str(const std::string& what);
  /// A matrix of any shape that fits in what is left.
  Matrix matrix(const std::string& what);
  /// A matrix of exactly `rows` x `cols` (a network's layer as the run's config builds it).
  void matrixInto(Matrix& m, const std::string& what);
  void vectorInto(Vector& v, const std::string& what);
  /// A count that must lie in [0, max]; `what` names it in the error.
  std::int64_t count(const std::string& what, std::int64_t max);
  /// Throws unless every byte was read.
  void expectEnd() const;
  [[noreturn]] void fail(const std::string& problem) const;
  const std::string& origin() const { return origin_; }
  std::size_t left() const { return data_.size() - pos_; }

 private:
  void need(std::size_t n, const std::string& what) const;
  std::string data_, origin_;
  std::size_t pos_ = 0;
};

/// Write a state file: header (magic "GCPSTATE", `kind` padded to 8 bytes, `version`, payload size), the payload and
/// a 64-bit checksum over both. Atomic: written to path.tmp, fsynced, the file it replaces kept as path.prev, renamed
/// into place and the folder fsynced, so a crash at any point leaves a complete file at path or at path.prev.
void writeStateFile(const std::string& path, const std::string& kind, std::uint32_t version, const std::string& payload);

/// Read and verify a state file: magic, kind, version, payload size against the file's size, checksum.
StateReader readStateFile(const std::string& path, const std::string& kind, std::uint32_t version);

/// True when the file starts with the state-file magic (older checkpoints do not).
bool isStateFile(const std::string& path);

/// The checksum of the state files (FNV-1a over 64-bit words, then the tail bytes).
std::uint64_t stateChecksum(const char* p, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL);

}  // namespace gcp::core
