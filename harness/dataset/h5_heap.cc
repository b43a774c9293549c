#include "harness/dataset/h5_heap.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <map>
#include <mutex>
#include <utility>

namespace tts::dataset::h5 {

namespace {

// Global heap collection, format version 1, with 8-byte lengths: "GCOL", version, 3 reserved,
// collection size (8), then objects of index (2), reference count (2), reserved (4), size (8)
// and data padded to 8 bytes. Object 0 is the free space; its size counts its own header and
// is not padded.
constexpr size_t kCollectionHeader = 16;
constexpr size_t kObjectHeader = 16;
// Far above any collection the writer makes (they hold strings of a few kB); a bigger one is
// refused rather than read into memory.
constexpr uint64_t kMaxCollectionBytes = 64ull << 20;
constexpr char kRawVlenTag[] = "tts raw vlen string";

uint64_t Le(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// The conversion from a stored vlen string to RawVlen: the stored form is already the 16 bytes
// of a RawVlen, so there is nothing to do but to accept only that pair of types.
herr_t KeepStoredForm(hid_t src, hid_t dst, H5T_cdata_t* cdata, size_t, size_t, size_t, void*, void*, hid_t) {
  if (cdata->command == H5T_CONV_INIT) {
    if (H5Tis_variable_str(src) <= 0 || H5Tget_size(src) != sizeof(RawVlen) || H5Tget_class(dst) != H5T_OPAQUE)
      return -1;
    char* tag = H5Tget_tag(dst);
    const bool ours = tag != nullptr && std::strcmp(tag, kRawVlenTag) == 0;
    H5free_memory(tag);
    if (!ours) return -1;
    cdata->need_bkg = H5T_BKG_NO;
  }
  return 0;
}

// A collection's objects by index: offset of the object's data and its size.
struct Collection {
  std::vector<uint8_t> bytes;
  std::map<unsigned, std::pair<size_t, uint64_t>> objects;
};

class FileBytes {
 public:
  FileBytes(hid_t obj, const Loc& loc) : loc_(loc) {
    const Handle file(H5Iget_file_id(obj), H5Fclose);
    void* handle = nullptr;
    if (!file.valid() || H5Fget_vfd_handle(file.get(), H5P_DEFAULT, &handle) < 0 || handle == nullptr)
      Fail(loc.file, loc.path, "cannot reach the file to read its strings");
    fd_ = *static_cast<int*>(handle);  // sec2, the default driver: a POSIX descriptor
    struct stat st {};
    if (::fstat(fd_, &st) != 0) Fail(loc.file, loc.path, "cannot stat the file");
    size_ = static_cast<uint64_t>(st.st_size);
  }

  const Collection& At(uint64_t addr) {
    auto it = cache_.find(addr);
    if (it != cache_.end()) return it->second;
    const std::string where = "global heap collection at byte " + std::to_string(addr);
    uint8_t header[kCollectionHeader];
    Read(addr, header, sizeof header, where);
    if (std::memcmp(header, "GCOL", 4) != 0) Fail(loc_.file, loc_.path, where + ": no collection there");
    const uint64_t size = Le(header + 8, 8);
    if (size < kCollectionHeader || size > kMaxCollectionBytes || size > size_ - addr)
      Fail(loc_.file, loc_.path, where + ": bad size " + std::to_string(size));
    Collection c;
    c.bytes.resize(static_cast<size_t>(size));
    Read(addr, c.bytes.data(), c.bytes.size(), where);
    const std::string problem = GlobalHeapProblem(c.bytes.data(), c.bytes.size());
    if (!problem.empty()) Fail(loc_.file, loc_.path, where + ": " + problem);
    for (size_t at = kCollectionHeader; c.bytes.size() - at >= kObjectHeader;) {
      const auto index = static_cast<unsigned>(Le(&c.bytes[at], 2));
      const uint64_t object = Le(&c.bytes[at + 8], 8);
      if (index == 0) break;  // the free space: the rest
      c.objects[index] = {at + kObjectHeader, object};
      at += kObjectHeader + static_cast<size_t>((object + 7) & ~uint64_t{7});
    }
    return cache_.emplace(addr, std::move(c)).first->second;
  }

 private:
  void Read(uint64_t addr, uint8_t* out, size_t n, const std::string& where) const {
    if (addr > size_ || n > size_ - addr) Fail(loc_.file, loc_.path, where + ": past the end of the file");
    for (size_t done = 0; done < n;) {
      const ssize_t got = ::pread(fd_, out + done, n - done, static_cast<off_t>(addr + done));
      if (got <= 0) Fail(loc_.file, loc_.path, where + ": cannot read");
      done += static_cast<size_t>(got);
    }
  }

  Loc loc_;
  int fd_ = -1;
  uint64_t size_ = 0;
  std::map<uint64_t, Collection> cache_;
};

}  // namespace

Handle RawVlenType() {
  static std::once_flag once;
  std::call_once(once, [] {
    Handle vlen = VlenStringType();
    Handle raw(H5Tcreate(H5T_OPAQUE, sizeof(RawVlen)), H5Tclose);
    H5Tset_tag(raw.get(), kRawVlenTag);
    H5Tregister(H5T_PERS_SOFT, "tts_keep_stored_vlen", vlen.get(), raw.get(), KeepStoredForm);
  });
  Handle raw(H5Tcreate(H5T_OPAQUE, sizeof(RawVlen)), H5Tclose);
  H5Tset_tag(raw.get(), kRawVlenTag);
  return raw;
}

std::vector<std::string> ResolveVlenStrings(hid_t obj, const std::vector<RawVlen>& ids, const Loc& loc) {
  std::vector<std::string> out;
  out.reserve(ids.size());
  FileBytes file(obj, loc);
  for (const RawVlen& id : ids) {
    const uint64_t length = Le(id.bytes, 4);
    const uint64_t addr = Le(id.bytes + 4, 8);
    const auto index = static_cast<unsigned>(Le(id.bytes + 12, 4));
    if (length == 0) {  // an empty (or null) string has no heap object
      out.emplace_back();
      continue;
    }
    const Collection& c = file.At(addr);
    const auto object = c.objects.find(index);
    if (object == c.objects.end())
      Fail(loc.file, loc.path,
           "string in heap object " + std::to_string(index) + " of the collection at byte " + std::to_string(addr) +
               ", which has no such object");
    if (length > object->second.second)
      Fail(loc.file, loc.path,
           "string of " + std::to_string(length) + " bytes in a heap object of " +
               std::to_string(object->second.second));
    out.emplace_back(reinterpret_cast<const char*>(&c.bytes[object->second.first]), static_cast<size_t>(length));
  }
  return out;
}

std::string GlobalHeapProblem(const uint8_t* data, size_t size) {
  if (size < kCollectionHeader || std::memcmp(data, "GCOL", 4) != 0) return "no collection header";
  if (data[4] != 1) return "version " + std::to_string(data[4]) + ", expected 1";
  const uint64_t collection = Le(data + 8, 8);
  if (collection != size) return "says " + std::to_string(collection) + " bytes, holds " + std::to_string(size);
  for (size_t at = kCollectionHeader; size - at >= kObjectHeader;) {
    const size_t left = size - at;
    const auto index = static_cast<unsigned>(Le(data + at, 2));
    const uint64_t object = Le(data + at + 8, 8);
    const std::string what = "object " + std::to_string(index) + " at offset " + std::to_string(at);
    if (object > left) return what + " is larger than the rest of the collection";
    const uint64_t need = index == 0 ? object : kObjectHeader + ((object + 7) & ~uint64_t{7});
    if (need == 0) return what + ": a free space of size 0";
    if (need > left) return what + " runs past the end of the collection";
    if (index == 0) break;
    at += static_cast<size_t>(need);
  }
  return "";
}

}  // namespace tts::dataset::h5
