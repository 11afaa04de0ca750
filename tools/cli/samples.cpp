#include "samples.h"

#include <fstream>

#include "io/binary_file.h"
#include "math/error.h"

namespace cli {

namespace {
constexpr char kMagic[8] = {'F', 'P', 'K', 'S', 'M', 'P', 'L', '1'};
// Version 2 adds the order samples after the others; version 1 files (runs begun before) still restore.
constexpr uint32_t kVersion = 2;

// The format version of a samples file (bytes 8..12, little-endian), 0 if it is too short to say.
uint32_t file_version(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[12] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return 0;
  return h[8] | (h[9] << 8) | (h[10] << 16) | (static_cast<uint32_t>(h[11]) << 24);
}
}  // namespace

void SummarySamples::add(const fpk::Observables& o) {
  samples_.push_back({o.step, o.packing_fraction, o.pressure, o.temperature_trans, o.temperature_rot});
}

void SummarySamples::save(const std::string& path, uint64_t step) const {
  fpk::BinaryWriter w;
  w.put_u64(total_);
  w.put_u64(every_);
  w.put_u64(step);
  w.put_u64(samples_.size());
  for (const Sample& s : samples_) {
    w.put_u64(s.step);
    w.put_double(s.packing_fraction);
    w.put_double(s.pressure);
    w.put_double(s.t_trans);
    w.put_double(s.t_rot);
  }
  w.put_u64(order_.size());
  for (const OrderSample& o : order_) {
    w.put_u64(o.step);
    w.put_double(o.p2);
  }
  w.write_atomically(path, kMagic, kVersion);
}

std::string SummarySamples::restore(const std::string& path, uint64_t step) {
  samples_.clear();
  order_.clear();
  const std::string lost = "; the summary averages only the samples after step " + std::to_string(step);
  if (!std::ifstream(path)) return "no samples file '" + path + "'" + lost;
  const uint32_t version = file_version(path) == 1 ? 1 : kVersion;
  fpk::BinaryReader r = fpk::BinaryReader::open(path, kMagic, version);
  const uint64_t total = r.get_u64(), every = r.get_u64(), saved_at = r.get_u64(), n = r.get_u64();
  if (total != total_ || every != every_)
    return "samples file '" + path + "' belongs to a run of " + std::to_string(total) + " steps, not " +
           std::to_string(total_) + lost;
  if (n > r.remaining() / 40) throw fpk::Error("samples file '" + path + "': sample count exceeds the file size");
  for (uint64_t i = 0; i < n; ++i) {
    Sample s;
    s.step = r.get_u64();
    s.packing_fraction = r.get_double();
    s.pressure = r.get_double();
    s.t_trans = r.get_double();
    s.t_rot = r.get_double();
    // Samples past the checkpoint were taken by the interrupted run after it saved; they come again.
    if (s.step <= step) samples_.push_back(s);
  }
  if (version >= 2) {
    const uint64_t m = r.get_u64();
    if (m > r.remaining() / 16) throw fpk::Error("samples file '" + path + "': order sample count exceeds the file size");
    for (uint64_t i = 0; i < m; ++i) {
      OrderSample o;
      o.step = r.get_u64();
      o.p2 = r.get_double();
      if (o.step <= step) order_.push_back(o);
    }
  }
  r.expect_end();
  // The samples file is always saved before its checkpoint, so an older one means a failed save.
  if (saved_at < step)
    return "samples file '" + path + "' ends at step " + std::to_string(saved_at) + ", before the checkpoint's step " +
           std::to_string(step) + "; samples in between are missing from the summary";
  return "";
}

}  // namespace cli
