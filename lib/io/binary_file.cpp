#include "io/binary_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/hash.h"
#include "math/error.h"

namespace fpk {
namespace {

constexpr size_t kHeaderSize = 8 + 4 + 8;
constexpr size_t kChecksumSize = 8;

void append_le(std::vector<unsigned char>& buf, uint64_t v, size_t len) {
  for (size_t i = 0; i < len; ++i) buf.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

uint64_t read_le(const unsigned char* p, size_t len) {
  uint64_t v = 0;
  for (size_t i = 0; i < len; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

uint64_t checksum(const unsigned char* data, size_t len) {
  StateHasher h;
  h.add_bytes(data, len);
  return h.value();
}

std::string where(const std::string& path) { return "checkpoint '" + path + "': "; }

// Magic bytes may be arbitrary; escape them so messages stay printable.
std::string show_magic(const unsigned char* m, size_t len) {
  std::string s = "\"";
  for (size_t i = 0; i < len; ++i) {
    if (m[i] >= 0x20 && m[i] < 0x7f && m[i] != '"' && m[i] != '\\') {
      s += static_cast<char>(m[i]);
    } else {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", m[i]);
      s += esc;
    }
  }
  return s + "\"";
}

[[noreturn]] void throw_errno(const std::string& path, const std::string& what, int err) {
  throw IoError(where(path) + what + ": " + std::strerror(err));
}

std::string parent_dir(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

void BinaryWriter::put_u32(uint32_t v) { append_le(payload_, v, 4); }
void BinaryWriter::put_u64(uint64_t v) { append_le(payload_, v, 8); }
void BinaryWriter::put_i32(int32_t v) { append_le(payload_, static_cast<uint32_t>(v), 4); }
void BinaryWriter::put_i64(int64_t v) { append_le(payload_, static_cast<uint64_t>(v), 8); }

void BinaryWriter::put_double(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  put_u64(bits);
}

void BinaryWriter::put_string(const std::string& s) {
  put_u64(s.size());
  put_bytes(s.data(), s.size());
}

void BinaryWriter::put_bytes(const void* data, size_t len) {
  const auto* p = static_cast<const unsigned char*>(data);
  payload_.insert(payload_.end(), p, p + len);
}

void write_file_atomically(const std::string& path, const void* data, size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  const std::string tmp = path + ".tmp";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw_errno(path, "cannot create temporary file '" + tmp + "'", errno);

  auto fail = [&](const std::string& what, int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw_errno(path, what, err);
  };

  size_t done = 0;
  while (done < size) {
    ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed after " + std::to_string(done) + " of " + std::to_string(size) + " bytes", errno);
    }
    // A zero-byte write makes no progress; treat it like a full disk rather than spin.
    if (n == 0) fail("write made no progress at byte " + std::to_string(done), ENOSPC);
    done += static_cast<size_t>(n);
  }
  // Without fsync the rename can reach the disk before the data, and a crash
  // would leave an empty or partial file under the final name.
  if (::fsync(fd) != 0) fail("fsync failed", errno);
  int rc = ::close(fd);
  fd = -1;
  if (rc != 0) fail("close failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '" + tmp + "' over it", errno);

  // Makes the rename itself durable. Best effort only: the new file is already
  // in place, and some filesystems refuse fsync on directories.
  int dfd = ::open(parent_dir(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, text.data(), text.size());
}

void BinaryWriter::write_atomically(const std::string& path, const char magic[8], uint32_t version) const {
  std::vector<unsigned char> buf;
  buf.reserve(kHeaderSize + payload_.size() + kChecksumSize);
  buf.insert(buf.end(), magic, magic + 8);
  append_le(buf, version, 4);
  append_le(buf, payload_.size(), 8);
  buf.insert(buf.end(), payload_.begin(), payload_.end());
  append_le(buf, checksum(buf.data(), buf.size()), 8);

  write_file_atomically(path, buf.data(), buf.size());
}

BinaryReader BinaryReader::open(const std::string& path, const char magic[8], uint32_t expected_version) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw_errno(path, "cannot open", errno);
  std::vector<unsigned char> data;
  struct stat st;
  if (::fstat(fd, &st) == 0 && st.st_size > 0) data.reserve(static_cast<size_t>(st.st_size));
  unsigned char chunk[65536];
  for (;;) {
    ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      throw_errno(path, "read failed", err);
    }
    if (n == 0) break;
    data.insert(data.end(), chunk, chunk + n);
  }
  ::close(fd);

  const size_t size = data.size();
  const auto* m = reinterpret_cast<const unsigned char*>(magic);
  const size_t have_magic = size < 8 ? size : 8;
  if (have_magic > 0 && std::memcmp(data.data(), m, have_magic) != 0)
    throw IoError(where(path) + "not a fillerpack checkpoint of this kind (starts with " +
                show_magic(data.data(), have_magic) + ", expected magic " + show_magic(m, 8) + ")");
  if (size >= 12) {
    uint32_t version = static_cast<uint32_t>(read_le(data.data() + 8, 4));
    if (version != expected_version)
      throw IoError(where(path) + "written by format version " + std::to_string(version) +
                  ", this build reads version " + std::to_string(expected_version));
  }
  if (size < kHeaderSize)
    throw IoError(where(path) + "truncated at byte " + std::to_string(size) + " (header is " +
                std::to_string(kHeaderSize) + " bytes)");
  const uint64_t len = read_le(data.data() + 12, 8);
  const size_t room = size < kHeaderSize + kChecksumSize ? 0 : size - kHeaderSize - kChecksumSize;
  if (size < kHeaderSize + kChecksumSize || len > room)
    throw IoError(where(path) + "truncated at byte " + std::to_string(size) + " (expected " + std::to_string(len) +
                " bytes of payload and an 8-byte checksum after the " + std::to_string(kHeaderSize) +
                "-byte header)");
  if (len < room)
    throw IoError(where(path) + std::to_string(room - len) + " bytes of trailing garbage after the checksum (file is " +
                std::to_string(size) + " bytes, header promises " + std::to_string(len) + " bytes of payload)");
  const size_t end = kHeaderSize + static_cast<size_t>(len);
  if (checksum(data.data(), end) != read_le(data.data() + end, 8))
    throw IoError(where(path) + "checksum mismatch: file is corrupt");
  return BinaryReader(path, std::move(data), kHeaderSize, end);
}

const unsigned char* BinaryReader::take(size_t len, const char* what) {
  if (len > remaining())
    throw IoError(where(path_) + "reading " + what + " of " + std::to_string(len) + " bytes at payload offset " +
                std::to_string(pos_ - begin_) + " runs past the end of the " + std::to_string(end_ - begin_) +
                "-byte payload");
  const unsigned char* p = data_.data() + pos_;
  pos_ += len;
  return p;
}

uint64_t BinaryReader::get_le(size_t len, const char* what) { return read_le(take(len, what), len); }

uint32_t BinaryReader::get_u32() { return static_cast<uint32_t>(get_le(4, "u32")); }
uint64_t BinaryReader::get_u64() { return get_le(8, "u64"); }

// memcpy rather than a cast: unsigned-to-signed conversion of out-of-range
// values is implementation-defined before C++20.
int32_t BinaryReader::get_i32() {
  uint32_t u = static_cast<uint32_t>(get_le(4, "i32"));
  int32_t v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

int64_t BinaryReader::get_i64() {
  uint64_t u = get_le(8, "i64");
  int64_t v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

double BinaryReader::get_double() {
  uint64_t u = get_le(8, "double");
  double v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

std::string BinaryReader::get_string() {
  const size_t start = pos_;
  uint64_t len = get_le(8, "string length");
  // Checked before allocating, so a corrupt length cannot ask for terabytes;
  // the rewind keeps a failed read from consuming anything, like other reads.
  if (len > remaining()) {
    pos_ = start;
    throw IoError(where(path_) + "string of " + std::to_string(len) + " bytes at payload offset " +
                std::to_string(start - begin_) + " runs past the end of the " + std::to_string(end_ - begin_) +
                "-byte payload");
  }
  const unsigned char* p = take(static_cast<size_t>(len), "string");
  return std::string(reinterpret_cast<const char*>(p), static_cast<size_t>(len));
}

void BinaryReader::get_bytes(void* out, size_t len) {
  const unsigned char* p = take(len, "bytes");
  if (len > 0) std::memcpy(out, p, len);
}

void BinaryReader::expect_end() const {
  if (!at_end())
    throw IoError(where(path_) + std::to_string(remaining()) + " unread bytes at end of payload (read " +
                std::to_string(pos_ - begin_) + " of " + std::to_string(end_ - begin_) + ")");
}

}  // namespace fpk
