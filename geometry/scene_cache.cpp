#include "geometry/scene_cache.h"

#include "geometry/atomic_file.h"
#include "geometry/input_error.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>

namespace rrrt::geometry {
namespace {

namespace fs = std::filesystem;

// Bumped whenever a payload's layout changes: older files are then stale.
constexpr std::uint32_t kFormatVersion = 1;
constexpr char kMagic[8] = {'R', 'R', 'R', 'T', 'C', 'A', 'C', 'H'};
// Byte order and the sizes the payloads are laid out with.
constexpr std::uint32_t kLayout =
    0x01020304u ^ (static_cast<std::uint32_t>(sizeof(void*)) << 24) ^ (static_cast<std::uint32_t>(sizeof(long)) << 16);
// The payload starts at a multiple of this in the file.
constexpr std::size_t kPayloadAlignment = 64;
// Where the payload's size and checksum sit in the header.
constexpr std::streamoff kSizeOffset = 8 + 4 + 4 + 8;

std::mutex settings_mutex;
SceneCacheSettings settings;

constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ull, kPrime2 = 0xC2B2AE3D27D4EB4Full,
                        kPrime3 = 0x165667B19E3779F9ull, kPrime4 = 0x85EBCA77C2B2AE63ull;

std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
std::uint64_t round(std::uint64_t acc, std::uint64_t input) { return rotl(acc + input * kPrime2, 31) * kPrime1; }
std::uint64_t word(const unsigned char* p) {
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}

std::string hex(std::uint64_t v) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

void say(const std::string& text) { std::cerr << "rrrt: scene cache: " << text << "\n"; }

class MappedFile final : public MappedPayload {
 public:
  MappedFile(void* base, std::size_t size) : base_(base), size_(size) {}
  ~MappedFile() override { ::munmap(base_, size_); }
  const char* begin() const override { return payload_; }
  const char* end() const override { return static_cast<const char*>(base_) + size_; }
  const char* file_begin() const { return static_cast<const char*>(base_); }
  void set_payload(const char* p) { payload_ = p; }

 private:
  void* base_;
  std::size_t size_;
  const char* payload_ = nullptr;
};

std::unique_ptr<MappedFile> map_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size <= 0) {
    ::close(fd);
    return nullptr;
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  void* base = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (base == MAP_FAILED) return nullptr;
  return std::make_unique<MappedFile>(base, size);
}

// Why the mapped file cannot be used for `entry` ("" when it can), and
// whether that makes it stale (rather than corrupt).
std::string check_header(const CacheEntry& entry, const std::string& program, MappedFile& file, bool& stale) {
  stale = false;
  try {
    CacheReader in(file.file_begin(), file.end());
    char magic[8];
    in.raw(magic, sizeof magic);
    if (std::memcmp(magic, kMagic, sizeof magic) != 0) return "not an rrrt cache file";
    const auto format = in.value<std::uint32_t>();
    const auto layout = in.value<std::uint32_t>();
    const auto key = in.value<std::uint64_t>();
    const auto size = in.value<std::uint64_t>();
    const auto checksum = in.value<std::uint64_t>();
    const std::string kind = in.text(), written_by = in.text();
    in.align(kPayloadAlignment);
    stale = true;
    if (format != kFormatVersion)
      return "cache format " + std::to_string(format) + ", expected " + std::to_string(kFormatVersion);
    if (layout != kLayout) return "written on a machine of another byte order or word size";
    if (written_by != program) return "written by " + written_by + ", this is " + program;
    if (key != entry.key) return "its meshes changed since it was written";
    stale = false;
    if (kind != entry.kind) return "holds a " + kind + " entry, expected " + entry.kind;
    if (in.remaining() != size)
      return "payload of " + std::to_string(in.remaining()) + " bytes, header says " + std::to_string(size) +
             " (truncated?)";
    if (hash_bytes(in.position(), in.remaining()) != checksum) return "checksum mismatch";
    file.set_payload(in.position());
    return "";
  } catch (const CacheFormatError&) {
    return "header ends early";
  }
}

}  // namespace

void set_scene_cache_settings(const SceneCacheSettings& s) {
  std::lock_guard<std::mutex> lock(settings_mutex);
  settings = s;
}

SceneCacheSettings scene_cache_settings() {
  std::lock_guard<std::mutex> lock(settings_mutex);
  return settings;
}

std::string default_scene_cache_dir() {
  if (const char* dir = std::getenv("RRRT_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "rrrt").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "rrrt").string();
  return {};
}

StreamHash::StreamHash(std::uint64_t seed) : lane_{seed + kPrime1 + kPrime2, seed + kPrime2, seed, seed - kPrime1} {}

void StreamHash::block(const unsigned char* p) {
  for (int i = 0; i < 4; ++i) lane_[i] = round(lane_[i], word(p + 8 * i));
}

void StreamHash::update(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += size;
  if (pending_size_ > 0) {
    const std::size_t take = std::min(size, sizeof pending_ - pending_size_);
    std::memcpy(pending_ + pending_size_, p, take);
    pending_size_ += take;
    p += take;
    size -= take;
    if (pending_size_ < sizeof pending_) return;
    block(pending_);
    pending_size_ = 0;
  }
  for (; size >= 32; p += 32, size -= 32) block(p);
  std::memcpy(pending_, p, size);
  pending_size_ = size;
}

std::uint64_t StreamHash::digest() const {
  std::uint64_t h = rotl(lane_[0], 1) + rotl(lane_[1], 7) + rotl(lane_[2], 12) + rotl(lane_[3], 18);
  for (std::uint64_t lane : lane_) h = (h ^ round(0, lane)) * kPrime1 + kPrime4;
  h += total_;
  std::size_t i = 0;
  for (; i + 8 <= pending_size_; i += 8) h = rotl(h ^ round(0, word(pending_ + i)), 27) * kPrime1 + kPrime4;
  for (; i < pending_size_; ++i) h = rotl(h ^ (pending_[i] * kPrime3), 11) * kPrime1;
  h ^= h >> 33;
  h *= kPrime2;
  h ^= h >> 29;
  h *= kPrime3;
  return h ^ (h >> 32);
}

std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed) {
  StreamHash h(seed);
  h.update(data, size);
  return h.digest();
}

void CacheWriter::raw(const void* data, std::size_t size) {
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  hash_.update(data, size);
  size_ += size;
}

void CacheReader::raw(void* out, std::size_t size) {
  if (size > static_cast<std::size_t>(end_ - p_)) fail();
  if (size > 0) std::memcpy(out, p_, size);
  p_ += size;
}

void CacheReader::fail() const { throw CacheFormatError(); }

void CacheReader::align(std::size_t alignment) {
  const auto offset = static_cast<std::size_t>(p_ - begin_);
  const std::size_t pad = (alignment - offset % alignment) % alignment;
  if (pad > remaining()) fail();
  p_ += pad;
}

void CacheWriter::align(std::size_t alignment) {
  static const char zeros[64] = {};
  raw(zeros, (alignment - size_ % alignment) % alignment);
}

std::string cache_entry_path(const CacheEntry& entry) {
  const SceneCacheSettings s = scene_cache_settings();
  if (!s.enabled || s.dir.empty()) return {};
  // Named for the program too: another build's entries are never opened
  // (so never reported), only this build's can be stale.
  const std::uint64_t program = hash_bytes(s.program.data(), s.program.size());
  return (fs::path(s.dir) /
          (entry.kind + "-" + hex(hash_bytes(entry.name.data(), entry.name.size(), program)) + ".rrrt"))
      .string();
}

std::unique_ptr<MappedPayload> open_cache_entry(const CacheEntry& entry) {
  const std::string path = cache_entry_path(entry);
  if (path.empty()) return nullptr;
  std::unique_ptr<MappedFile> file = map_file(path);
  if (!file) return nullptr;  // no entry yet
  bool stale = false;
  const std::string why = check_header(entry, scene_cache_settings().program, *file, stale);
  if (!why.empty()) {
    say(path + " (" + entry.name + "): " + (stale ? "stale" : "corrupt") + ": " + why + "; rebuilding");
    return nullptr;
  }
  if (scene_cache_settings().report_hits) say("mapped " + path + " (" + entry.name + ")");
  return file;
}

void report_unreadable_entry(const CacheEntry& entry, const std::string& why) {
  say(cache_entry_path(entry) + " (" + entry.name + "): corrupt: " + why + "; rebuilding");
}

void store_cache_entry(const CacheEntry& entry, const std::function<void(CacheWriter&)>& fill) {
  const std::string path = cache_entry_path(entry);
  if (path.empty()) return;
  const SceneCacheSettings s = scene_cache_settings();
  try {
    std::error_code ec;
    fs::create_directories(s.dir, ec);
    AtomicFile file(path, "scene cache file", true);
    CacheWriter header(file.stream());
    header.raw(kMagic, sizeof kMagic);
    header.value(kFormatVersion);
    header.value(kLayout);
    header.value(entry.key);
    header.value(std::uint64_t{0});  // payload size and checksum, once known
    header.value(std::uint64_t{0});
    header.text(entry.kind);
    header.text(s.program);
    header.align(kPayloadAlignment);  // so that payload arrays map in place
    CacheWriter payload(file.stream());
    fill(payload);
    file.stream().seekp(kSizeOffset);
    const std::uint64_t size = payload.size(), checksum = payload.checksum();
    file.stream().write(reinterpret_cast<const char*>(&size), sizeof size);
    file.stream().write(reinterpret_cast<const char*>(&checksum), sizeof checksum);
    file.commit();
    if (s.report_hits) say("wrote " + path + " (" + entry.name + ")");
  } catch (const std::exception& e) {
    say(std::string("not written: ") + e.what());
  }
}

}  // namespace rrrt::geometry
