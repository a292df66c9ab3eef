#pragma once
// The scene cache: what loading a large scene builds (meshes as read, the
// exact backend's prepared scene), kept in files so that the next run maps
// them instead of building them again.
//
// An entry is one file, named by its kind and by what it was built from
// (the mesh paths), and checked before use against a key of what it must
// hold: the format, the program's version and revision, and the contents of
// the meshes (a 64-bit hash). A file that fails any check (another program
// version or changed meshes: stale; a bad header, size or checksum: corrupt)
// is reported on stderr and rebuilt, never trusted. Files are written
// through a per-process temporary renamed into place, so concurrent runs
// (rrrt bench) never see half a file.
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace rrrt::geometry {

/// Where the cache is and whether it is used (process-wide; the library's
/// default is off, the rrrt program turns it on).
struct SceneCacheSettings {
  bool enabled = false;
  std::string dir;           ///< created when missing
  std::string program;       ///< version and revision: entries of another program are stale
  bool report_hits = false;  ///< also say on stderr when an entry is used or written
};

void set_scene_cache_settings(const SceneCacheSettings& settings);
SceneCacheSettings scene_cache_settings();

/// $RRRT_CACHE_DIR, else $XDG_CACHE_HOME/rrrt, else $HOME/.cache/rrrt ("" when none is set).
std::string default_scene_cache_dir();

/// A 64-bit hash of a byte stream (not cryptographic: for keys and
/// checksums), fed in pieces of any size.
class StreamHash {
 public:
  explicit StreamHash(std::uint64_t seed = 0);
  void update(const void* data, std::size_t size);
  std::uint64_t digest() const;

 private:
  void block(const unsigned char* p);
  std::uint64_t lane_[4];
  unsigned char pending_[32];
  std::size_t pending_size_ = 0;
  std::uint64_t total_ = 0;
};

/// hash of one buffer.
std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed = 0);

/// Writes a payload in a fixed layout (this machine's byte order and type
/// sizes, recorded in the header) to a stream, hashing it as it goes.
class CacheWriter {
 public:
  explicit CacheWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof v);
  }
  /// `count` elements of a type laid out as plain data (Eigen vectors, boxes).
  template <class T>
  void array(const T* data, std::size_t count) {
    value(static_cast<std::uint64_t>(count));
    raw(data, count * sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    array(v.data(), v.size());
  }
  void text(const std::string& s) { array(s.data(), s.size()); }
  /// An array that a reader may use in place (CacheReader::view): its
  /// elements start on a 16-byte boundary of the payload.
  template <class T>
  void aligned_array(const T* data, std::size_t count) {
    value(static_cast<std::uint64_t>(count));
    align(16);
    raw(data, count * sizeof(T));
  }
  /// Zero bytes up to a multiple of `alignment` from the payload's start.
  void align(std::size_t alignment);
  void raw(const void* data, std::size_t size);
  std::uint64_t size() const { return size_; }
  std::uint64_t checksum() const { return hash_.digest(); }

 private:
  std::ostream& out_;
  StreamHash hash_;
  std::uint64_t size_ = 0;
};

/// Reads what CacheWriter wrote; throws CacheFormatError past the end.
class CacheReader {
 public:
  CacheReader(const char* begin, const char* end) : begin_(begin), p_(begin), end_(end) {}
  template <class T>
  T value() {
    T v;
    raw(&v, sizeof v);
    return v;
  }
  template <class T>
  void vector(std::vector<T>& v) {
    const auto count = value<std::uint64_t>();
    if (count > static_cast<std::uint64_t>(end_ - p_) / sizeof(T)) fail();
    v.resize(static_cast<std::size_t>(count));
    raw(v.data(), v.size() * sizeof(T));
  }
  std::string text() {
    std::vector<char> c;
    vector(c);
    return std::string(c.begin(), c.end());
  }
  /// What CacheWriter::aligned_array wrote, in place: `count` elements at
  /// the returned pointer, valid while the mapping lives. The payload
  /// must start on a 16-byte boundary (a mapped file's does).
  template <class T>
  const T* view(std::size_t& count) {
    const auto n = value<std::uint64_t>();
    align(16);
    if (n > remaining() / sizeof(T) || reinterpret_cast<std::uintptr_t>(p_) % alignof(T) != 0) fail();
    const T* data = reinterpret_cast<const T*>(p_);
    p_ += n * sizeof(T);
    count = static_cast<std::size_t>(n);
    return data;
  }
  void align(std::size_t alignment);
  void raw(void* out, std::size_t size);
  bool done() const { return p_ == end_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  const char* position() const { return p_; }

 private:
  [[noreturn]] void fail() const;
  const char* begin_;
  const char* p_;
  const char* end_;
};

struct CacheFormatError : std::exception {
  const char* what() const noexcept override { return "cache payload ends early or has a bad count"; }
};

/// One kind of entry: `kind` names it in file names and messages.
struct CacheEntry {
  std::string kind;       ///< "mesh", "exact-scene"
  std::string name;       ///< what it was built from (paths), for the file name and messages
  std::uint64_t key = 0;  ///< contents it must hold (see hash_bytes)
};

/// The payload of a valid entry, mapped from its file (or null: no entry,
/// caching off, or a stale or corrupt file, reported on stderr).
class MappedPayload {
 public:
  virtual ~MappedPayload() = default;
  virtual const char* begin() const = 0;
  virtual const char* end() const = 0;
};
std::unique_ptr<MappedPayload> open_cache_entry(const CacheEntry& entry);

/// Writes the entry, its payload written by `fill` (nothing when caching is
/// off; a failure to write is reported on stderr, never fatal).
void store_cache_entry(const CacheEntry& entry, const std::function<void(CacheWriter&)>& fill);

/// The file that holds `entry` ("" when caching is off).
std::string cache_entry_path(const CacheEntry& entry);

/// Reports on stderr that a mapped payload could not be read (`why`) and will be rebuilt.
void report_unreadable_entry(const CacheEntry& entry, const std::string& why);

}  // namespace rrrt::geometry
