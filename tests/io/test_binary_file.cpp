#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "io/binary_file.h"
#include "io/hash.h"
#include "math/error.h"

namespace {

using fpk::BinaryReader;
using fpk::BinaryWriter;
using Bytes = std::vector<unsigned char>;

const char kMagic[8] = {'F', 'P', 'K', 'T', 'E', 'S', 'T', '1'};

uint64_t bits_of(double d) {
  uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

double from_bits(uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}

Bytes slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void spit(const std::string& path, const Bytes& b) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Runs fn, expects fpk::Error, and returns its message for further checks.
template <class Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const fpk::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected fpk::Error";
  return "";
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/fpk_binary_file_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr) << std::strerror(errno);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    // Tests may leave read-only directories; make them removable again.
    ::chmod(dir_.c_str(), 0755);
    for (auto& e : std::filesystem::recursive_directory_iterator(dir_, ec))
      if (e.is_directory(ec)) ::chmod(e.path().c_str(), 0755);
    std::filesystem::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }

  // A small valid file with a known payload, returned as raw bytes too.
  Bytes write_sample(const std::string& path, uint32_t version = 1) {
    BinaryWriter w;
    w.put_u64(0x0123456789abcdefULL);
    w.put_string("sample payload");
    w.put_double(1.5);
    w.write_atomically(path, kMagic, version);
    return slurp(path);
  }

  std::string dir_;
};

using BinaryFile = TempDir;

TEST_F(BinaryFile, RoundTripsEveryTypeBitExactly) {
  const std::vector<uint64_t> double_bits = {
      bits_of(0.0), bits_of(-0.0), bits_of(std::numeric_limits<double>::infinity()),
      bits_of(-std::numeric_limits<double>::infinity()), bits_of(std::numeric_limits<double>::quiet_NaN()),
      0x7ff8dead0000beefULL /* NaN with payload */, 0xfff8000000000001ULL /* negative NaN */,
      bits_of(std::numeric_limits<double>::denorm_min()), bits_of(std::numeric_limits<double>::max()),
      bits_of(-1.0 / 3.0)};
  const std::string with_nul("a\0b\xff", 4);
  const unsigned char raw[5] = {0, 1, 0x80, 0xfe, 0xff};

  BinaryWriter w;
  w.put_u32(0);
  w.put_u32(0xffffffffu);
  w.put_u64(0);
  w.put_u64(0xfedcba9876543210ULL);
  w.put_i32(std::numeric_limits<int32_t>::min());
  w.put_i32(-1);
  w.put_i32(std::numeric_limits<int32_t>::max());
  w.put_i64(std::numeric_limits<int64_t>::min());
  w.put_i64(-1);
  w.put_i64(std::numeric_limits<int64_t>::max());
  for (uint64_t b : double_bits) w.put_double(from_bits(b));
  w.put_string("");
  w.put_string(with_nul);
  w.put_bytes(raw, sizeof raw);
  const std::string path = file("all.bin");
  w.write_atomically(path, kMagic, 7);
  EXPECT_EQ(slurp(path).size(), 20 + w.size() + 8);
  EXPECT_FALSE(exists(path + ".tmp"));

  BinaryReader r = BinaryReader::open(path, kMagic, 7);
  EXPECT_EQ(r.get_u32(), 0u);
  EXPECT_EQ(r.get_u32(), 0xffffffffu);
  EXPECT_EQ(r.get_u64(), 0u);
  EXPECT_EQ(r.get_u64(), 0xfedcba9876543210ULL);
  EXPECT_EQ(r.get_i32(), std::numeric_limits<int32_t>::min());
  EXPECT_EQ(r.get_i32(), -1);
  EXPECT_EQ(r.get_i32(), std::numeric_limits<int32_t>::max());
  EXPECT_EQ(r.get_i64(), std::numeric_limits<int64_t>::min());
  EXPECT_EQ(r.get_i64(), -1);
  EXPECT_EQ(r.get_i64(), std::numeric_limits<int64_t>::max());
  for (uint64_t b : double_bits) EXPECT_EQ(bits_of(r.get_double()), b);
  EXPECT_EQ(r.get_string(), "");
  EXPECT_EQ(r.get_string(), with_nul);
  unsigned char back[5] = {};
  r.get_bytes(back, sizeof back);
  EXPECT_EQ(std::memcmp(back, raw, sizeof raw), 0);
  EXPECT_TRUE(r.at_end());
  r.expect_end();
}

TEST_F(BinaryFile, LittleEndianLayoutIsFixed) {
  BinaryWriter w;
  w.put_u32(0x04030201u);
  const std::string path = file("layout.bin");
  w.write_atomically(path, kMagic, 0x0a0b0c0du);
  const Bytes b = slurp(path);
  ASSERT_EQ(b.size(), 20u + 4u + 8u);
  EXPECT_EQ(std::memcmp(b.data(), kMagic, 8), 0);
  EXPECT_EQ(Bytes(b.begin() + 8, b.begin() + 12), (Bytes{0x0d, 0x0c, 0x0b, 0x0a}));
  EXPECT_EQ(Bytes(b.begin() + 12, b.begin() + 20), (Bytes{4, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(Bytes(b.begin() + 20, b.begin() + 24), (Bytes{1, 2, 3, 4}));
}

TEST_F(BinaryFile, TruncatedFileIsRefused) {
  const std::string path = file("cut.bin");
  const Bytes good = write_sample(path);
  for (size_t cut : {size_t{0}, size_t{3}, size_t{8}, size_t{12}, size_t{19}, size_t{20}, size_t{21},
                     good.size() - 9, good.size() - 8, good.size() - 1}) {
    spit(path, Bytes(good.begin(), good.begin() + static_cast<long>(cut)));
    const std::string msg = error_of([&] { BinaryReader::open(path, kMagic, 1); });
    EXPECT_NE(msg.find("truncated at byte " + std::to_string(cut)), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
  }
}

TEST_F(BinaryFile, TrailingGarbageIsRefused) {
  const std::string path = file("long.bin");
  Bytes b = write_sample(path);
  b.push_back(0);
  spit(path, b);
  const std::string msg = error_of([&] { BinaryReader::open(path, kMagic, 1); });
  EXPECT_NE(msg.find("trailing garbage"), std::string::npos) << msg;
}

TEST_F(BinaryFile, FlippedByteIsRefused) {
  const std::string path = file("flip.bin");
  const Bytes good = write_sample(path);
  Bytes bad = good;
  bad[25] ^= 0x10;  // inside the payload
  spit(path, bad);
  const std::string msg = error_of([&] { BinaryReader::open(path, kMagic, 1); });
  EXPECT_NE(msg.find("checksum mismatch"), std::string::npos) << msg;

  // Header bytes fail other checks first; what matters is that no single
  // flipped bit anywhere gets through.
  for (size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      bad = good;
      bad[i] ^= static_cast<unsigned char>(1u << bit);
      spit(path, bad);
      EXPECT_THROW(BinaryReader::open(path, kMagic, 1), fpk::Error) << "byte " << i << " bit " << bit;
    }
  }
}

TEST_F(BinaryFile, WrongMagicIsRefused) {
  const std::string path = file("magic.bin");
  write_sample(path);
  const char other[8] = {'F', 'P', 'K', 'T', 'E', 'S', 'T', '2'};
  const std::string msg = error_of([&] { BinaryReader::open(path, other, 1); });
  EXPECT_NE(msg.find("not a fillerpack checkpoint"), std::string::npos) << msg;

  spit(path, Bytes{'h', 'e', 'l', 'l', 'o', '\n'});
  EXPECT_NE(error_of([&] { BinaryReader::open(path, kMagic, 1); }).find("not a fillerpack checkpoint"),
            std::string::npos);
}

TEST_F(BinaryFile, WrongVersionNamesBothVersions) {
  const std::string path = file("version.bin");
  write_sample(path, 3);
  const std::string msg = error_of([&] { BinaryReader::open(path, kMagic, 4); });
  EXPECT_NE(msg.find("written by format version 3, this build reads version 4"), std::string::npos) << msg;
}

TEST_F(BinaryFile, ReadingPastEndOfPayloadThrows) {
  const std::string path = file("short.bin");
  BinaryWriter w;
  w.put_u64(1000);  // read back as a string length that the payload cannot hold
  w.put_u32(5);
  w.write_atomically(path, kMagic, 1);

  BinaryReader r = BinaryReader::open(path, kMagic, 1);
  EXPECT_NE(error_of([&] { r.get_string(); }).find("string of 1000 bytes"), std::string::npos);
  EXPECT_EQ(r.get_u64(), 1000u);  // failed reads consume nothing
  EXPECT_NE(error_of([&] { r.expect_end(); }).find("4 unread bytes"), std::string::npos);
  EXPECT_NE(error_of([&] { r.get_u64(); }).find("past the end"), std::string::npos);
  EXPECT_FALSE(r.at_end());
  EXPECT_EQ(r.get_u32(), 5u);
  EXPECT_TRUE(r.at_end());
  r.expect_end();
  EXPECT_THROW(r.get_u32(), fpk::Error);
  EXPECT_THROW(r.get_i32(), fpk::Error);
  EXPECT_THROW(r.get_i64(), fpk::Error);
  EXPECT_THROW(r.get_double(), fpk::Error);
  unsigned char x;
  EXPECT_THROW(r.get_bytes(&x, 1), fpk::Error);
  r.get_bytes(&x, 0);
}

TEST_F(BinaryFile, MissingFileIsIoError) {
  EXPECT_THROW(BinaryReader::open(file("absent.bin"), kMagic, 1), fpk::IoError);
}

TEST_F(BinaryFile, UnwritableDirectoryThrowsAndKeepsExistingFile) {
  const std::string path = file("keep.bin");
  const Bytes before = write_sample(path);
  ASSERT_EQ(::chmod(dir_.c_str(), 0555), 0);
  if (::access(dir_.c_str(), W_OK) == 0) GTEST_SKIP() << "permissions are not enforced (running as root?)";
  BinaryWriter w;
  w.put_u64(42);
  EXPECT_THROW(w.write_atomically(path, kMagic, 1), fpk::IoError);
  EXPECT_EQ(slurp(path), before);
  EXPECT_FALSE(exists(path + ".tmp"));
}

TEST_F(BinaryFile, MissingDirectoryIsIoErrorNamingPath) {
  const std::string path = file("no/such/dir/x.bin");
  BinaryWriter w;
  try {
    w.write_atomically(path, kMagic, 1);
    FAIL() << "expected IoError";
  } catch (const fpk::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOENT)), std::string::npos) << e.what();
  }
}

// Unlike the permission test this also fails as root.
TEST_F(BinaryFile, BlockedTempPathKeepsExistingFile) {
  const std::string path = file("keep.bin");
  const Bytes before = write_sample(path);
  ASSERT_EQ(::mkdir((path + ".tmp").c_str(), 0755), 0);
  BinaryWriter w;
  w.put_u64(42);
  EXPECT_THROW(w.write_atomically(path, kMagic, 1), fpk::IoError);
  EXPECT_EQ(slurp(path), before);
}

TEST_F(BinaryFile, FailedRenameRemovesTempFile) {
  const std::string path = file("is_a_dir");
  ASSERT_EQ(::mkdir(path.c_str(), 0755), 0);
  write_sample(path + "/inside.bin");  // non-empty, so no platform lets rename replace it
  BinaryWriter w;
  w.put_u64(42);
  EXPECT_THROW(w.write_atomically(path, kMagic, 1), fpk::IoError);
  EXPECT_FALSE(exists(path + ".tmp"));
  EXPECT_TRUE(exists(path + "/inside.bin"));
}

// A file-size limit makes write() fail part way, like a full disk does.
TEST_F(BinaryFile, WriteFailingPartWayKeepsExistingFile) {
  const std::string path = file("keep.bin");
  const Bytes before = write_sample(path);

  pid_t pid = ::fork();
  ASSERT_GE(pid, 0) << std::strerror(errno);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim;
    ::getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = 4096;
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(10);
    BinaryWriter w;
    const std::vector<unsigned char> big(1 << 20, 0xab);
    w.put_bytes(big.data(), big.size());
    try {
      w.write_atomically(path, kMagic, 1);
    } catch (const fpk::IoError& e) {
      if (std::string(e.what()).find("write failed") == std::string::npos) ::_exit(12);
      ::_exit(exists(path + ".tmp") ? 13 : 0);
    } catch (...) {
      ::_exit(14);
    }
    ::_exit(11);  // the write should not have succeeded
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "child died, status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 setrlimit, 11 no error, 12 wrong message, 13 temp left, 14 wrong type";
  EXPECT_EQ(slurp(path), before);
  BinaryReader r = BinaryReader::open(path, kMagic, 1);
  EXPECT_EQ(r.get_u64(), 0x0123456789abcdefULL);
}

TEST_F(BinaryFile, OverwriteReplacesContents) {
  const std::string path = file("over.bin");
  write_sample(path);
  BinaryWriter w;
  w.put_i32(-7);
  w.write_atomically(path, kMagic, 2);
  BinaryReader r = BinaryReader::open(path, kMagic, 2);
  EXPECT_EQ(r.get_i32(), -7);
  r.expect_end();
}

uint64_t hash_u64s(std::initializer_list<uint64_t> words) {
  fpk::StateHasher h;
  for (uint64_t w : words) h.add_u64(w);
  return h.value();
}

TEST(StateHash, SameInputSameValue) {
  fpk::StateHasher a, b;
  for (fpk::StateHasher* h : {&a, &b}) {
    h->add_u64(12345);
    h->add_i64(-3);
    h->add_double(2.25);
    h->add_bytes("xyz", 3);
  }
  EXPECT_EQ(a.value(), b.value());
}

TEST(StateHash, OneBitChangesValue) {
  const uint64_t base = hash_u64s({0x1111, 0x2222, 0x3333});
  for (int bit = 0; bit < 64; ++bit)
    EXPECT_NE(hash_u64s({0x1111, 0x2222 ^ (uint64_t{1} << bit), 0x3333}), base) << bit;

  fpk::StateHasher d0, d1;
  d0.add_double(1.0);
  d1.add_double(std::nextafter(1.0, 2.0));
  EXPECT_NE(d0.value(), d1.value());

  unsigned char buf[13] = {};
  fpk::StateHasher b0;
  b0.add_bytes(buf, sizeof buf);
  buf[12] = 1;
  fpk::StateHasher b1;
  b1.add_bytes(buf, sizeof buf);
  EXPECT_NE(b0.value(), b1.value());
}

TEST(StateHash, OrderMatters) {
  EXPECT_NE(hash_u64s({1, 2}), hash_u64s({2, 1}));
  fpk::StateHasher ab_c, a_bc;
  ab_c.add_bytes("ab", 2);
  ab_c.add_bytes("c", 1);
  a_bc.add_bytes("a", 1);
  a_bc.add_bytes("bc", 2);
  EXPECT_NE(ab_c.value(), a_bc.value());
}

TEST(StateHash, LengthAndSignedZeroMatter) {
  EXPECT_NE(hash_u64s({}), hash_u64s({0}));
  EXPECT_NE(hash_u64s({0}), hash_u64s({0, 0}));
  fpk::StateHasher pz, nz;
  pz.add_double(0.0);
  nz.add_double(-0.0);
  EXPECT_NE(pz.value(), nz.value());
  fpk::StateHasher i, u;
  i.add_i64(-1);
  u.add_u64(~uint64_t{0});
  EXPECT_EQ(i.value(), u.value());  // same 64-bit word
}

// Pinned: if this fails, the hash function changed and every stored golden
// state hash and checkpoint checksum is invalidated.
TEST(StateHash, GoldenValue) {
  EXPECT_EQ(fpk::hex64(fpk::StateHasher().value()), "492b8d6066c09227");
  fpk::StateHasher h;
  h.add_u64(1);
  h.add_i64(-2);
  h.add_double(3.5);
  h.add_double(-0.0);
  h.add_bytes("fillerpack", 10);
  EXPECT_EQ(h.value(), 0xe0164f42697148dcULL);
  EXPECT_EQ(fpk::hex64(h.value()), "e0164f42697148dc");
}

TEST(StateHash, Hex64) {
  EXPECT_EQ(fpk::hex64(0), "0000000000000000");
  EXPECT_EQ(fpk::hex64(0x00ab00cd00ef0012ULL), "00ab00cd00ef0012");
  EXPECT_EQ(fpk::hex64(~uint64_t{0}), "ffffffffffffffff");
}

}  // namespace
