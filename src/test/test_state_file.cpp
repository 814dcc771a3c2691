// State files (checkpoint.bin, best.bin, resume.bin): a learner and a random stream survive the round trip
// exactly; truncation, bit flips, another kind or version and absurd sizes are refused with the file named, before
// anything is allocated; the file replaced is kept as .prev.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gcp_core/sac/sac.h"
#include "gcp_core/util/files.h"
#include "gcp_core/util/rng.h"
#include "gcp_core/util/state_file.h"

using namespace gcp::core;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gcp_state_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

SacBatch batch(Rng& rng) {
  SacBatch b;
  Matrix noise(3, 16);
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  b.input = noise;
  b.next_input = noise.reverse();
  b.action = noise.topRows(2);
  b.reward = noise.row(2).transpose();
  b.terminal = Vector::Zero(16);
  return b;
}

/// The error a read of `path` raises ("" when it is accepted).
std::string readError(const fs::path& path, const std::string& kind = "test", std::uint32_t version = 3) {
  try {
    readStateFile(path.string(), kind, version);
  } catch (const StateFileError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(StateFile, ALearnerResumedFromItsStateFileTakesTheSameNextStepsAsTheOriginal) {
  Rng rng(3), other(99);
  SacConfig cfg;
  cfg.hidden = {8, 8};
  Sac a(3, 2, cfg, rng), b(3, 2, cfg, other);
  for (int i = 0; i < 4; ++i) a.update(batch(rng), rng);
  StateWriter w;
  a.save(w);
  rng.save(w);
  const fs::path f = scratch("sac.bin");
  writeStateFile(f.string(), "test", 3, w.data());
  StateReader r = readStateFile(f.string(), "test", 3);
  b.load(r);
  Rng resumed(0);
  resumed.load(r);
  r.expectEnd();
  for (int i = 0; i < 3; ++i) {  // optimiser moments, temperature and the stream carry on identically
    const SacStats sa = a.update(batch(rng), rng), sb = b.update(batch(resumed), resumed);
    EXPECT_EQ(sa.critic_loss, sb.critic_loss);
    EXPECT_EQ(sa.alpha, sb.alpha);
  }
  for (int k = 0; k < 2; ++k) EXPECT_EQ((a.critic(k).layers()[1].w - b.critic(k).layers()[1].w).norm(), 0.f);
  EXPECT_EQ((a.actor().layers()[0].w - b.actor().layers()[0].w).norm(), 0.f);
}

TEST(StateFile, ARandomStreamResumesMidwayThroughAPairOfNormals) {
  Rng a(5);
  a.normal();  // leaves the second of the pair cached
  StateWriter w;
  a.save(w);
  StateReader r(w.data(), "memory");
  Rng b(0);
  b.load(r);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.normal(), b.normal());
  EXPECT_EQ(a.next(), b.next());
}

TEST(StateFile, TruncationsBitFlipsAndForeignFilesAreRefusedWithTheFileNamed) {
  StateWriter w;
  for (int i = 0; i < 300; ++i) w.pod(static_cast<double>(i));
  const fs::path f = scratch("damaged.bin");
  writeStateFile(f.string(), "test", 3, w.data());
  const std::string good = gcp::core::readFile(f);
  ASSERT_EQ(readError(f), "");
  int refused = 0, tried = 0;
  for (std::size_t cut = 0; cut < good.size(); cut += 37, ++tried) {
    std::ofstream(f, std::ios::binary) << good.substr(0, cut);
    const std::string e = readError(f);
    refused += e.rfind(f.string(), 0) == 0 || e.find(f.string()) != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(refused, tried) << "every truncation is refused, naming the file";
  refused = tried = 0;
  for (std::size_t at = 0; at < good.size(); at += 13, ++tried) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ (1 << (at % 8)));
    std::ofstream(f, std::ios::binary) << bad;
    refused += readError(f).empty() ? 0 : 1;
  }
  EXPECT_EQ(refused, tried) << "every bit flip is refused";
  std::ofstream(f, std::ios::binary) << good;
  EXPECT_NE(readError(f, "resume").find("holds a 'test' state, not 'resume'"), std::string::npos);
  EXPECT_NE(readError(f, "test", 4).find("is format version 3; this build reads version 4"), std::string::npos);
  std::ofstream(f, std::ios::binary) << "GCPCKPT1 and the raw floats of an older checkpoint, long enough for a header";
  EXPECT_NE(readError(f).find("is not a gcp state file"), std::string::npos);
}

TEST(StateFile, SizesAreCheckedAgainstWhatIsLeftBeforeAnythingIsAllocated) {
  StateWriter w;
  w.pod(std::int64_t{1} << 24);  // a matrix of 2^24 x 2^24 floats in a payload of a few bytes
  w.pod(std::int64_t{1} << 24);
  StateReader r(w.data(), "huge.bin");
  try {
    r.matrix("replay episode 0");
    FAIL() << "accepted";
  } catch (const StateFileError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.bin: replay episode 0 claims 16777216x16777216 floats"), std::string::npos) << e.what();
  }
  StateWriter neg;
  neg.pod(std::int64_t{-5});
  StateReader rn(neg.data(), "neg.bin");
  EXPECT_THROW(rn.count("replay episode count", 100), StateFileError);
  Matrix layer(4, 3);
  StateWriter shape;
  shape.matrix(Matrix::Zero(4, 5));
  StateReader rs(shape.data(), "shape.bin");
  try {
    rs.matrixInto(layer, "actor layer 0 weights");
    FAIL() << "accepted";
  } catch (const StateFileError& e) {
    EXPECT_NE(std::string(e.what()).find("actor layer 0 weights is 4x5, the run's configuration builds 4x3"), std::string::npos) << e.what();
  }
}

TEST(StateFile, TheFileReplacedIsKeptAsPrevAndNoTemporaryIsLeft) {
  const fs::path f = scratch("kept.bin");
  StateWriter one, two;
  one.pod(1);
  two.pod(2);
  writeStateFile(f.string(), "test", 3, one.data());
  writeStateFile(f.string(), "test", 3, two.data());
  EXPECT_EQ(readStateFile(f.string(), "test", 3).pod<int>("value"), 2);
  EXPECT_EQ(readStateFile(f.string() + ".prev", "test", 3).pod<int>("value"), 1);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}
