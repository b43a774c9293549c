#pragma once
// Internal to tts_dataset: RAII around HDF5 C ids and checked calls. Include only from the
// library's .cc files; no HDF5 type appears in a public header.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tts::dataset::h5 {

// Silences HDF5's own printing of its error stack, once per process; we report errors ourselves.
void SilenceHdf5Errors();

// The innermost message of HDF5's current error stack, "" if none.
std::string LastHdf5Error();

// runtime_error "FILE: PATH: WHAT (hdf5: DETAIL)".
[[noreturn]] void Fail(const std::string& file, const std::string& path, const std::string& what);

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      Reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  ~Handle() { Reset(); }
  void Reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t get() const { return id_; }
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Where an error happened, for messages.
struct Loc {
  std::string file;
  std::string path;
};

// Checked wrappers: throw via Fail on a negative id/status.
Handle Check(hid_t id, Handle::Closer close, const Loc& loc, const char* what);

// Opens an existing dataset file read-only, refusing one whose addresses or lengths are not 8
// bytes (the writer's; h5_heap.h decodes global heap IDs of that size).
Handle OpenForReading(const std::string& path);
void CheckStatus(herr_t status, const Loc& loc, const char* what);

Handle OpenGroup(hid_t parent, const std::string& name, const Loc& loc);
// An existing dataset, its filter pipeline checked before anything is read (h5_filters.h).
Handle OpenDataset(hid_t parent, const std::string& name, const Loc& loc);
bool LinkExists(hid_t parent, const std::string& name);
bool AttrExists(hid_t obj, const std::string& name);
// Names of the links in a group, in name order.
std::vector<std::string> ListLinks(hid_t group, const Loc& loc);
// K of "demo_K" (partial = false) or "demo_K.partial" (partial = true); -1 for other names.
int ParseDemoName(const std::string& name, bool* partial);
// Its inverse: "demo_K" or "demo_K.partial".
std::string DemoName(int k, bool partial);

// Attributes. Writers replace an existing attribute of the same name.
void WriteStringAttr(hid_t obj, const std::string& name, const std::string& value, const Loc& loc);
// A string array attribute of shape dims (row-major; product(dims) == values.size()).
void WriteStringArrayAttr(hid_t obj, const std::string& name, const std::vector<std::string>& values,
                          const std::vector<hsize_t>& dims, const Loc& loc);
void WriteInt64Attr(hid_t obj, const std::string& name, int64_t value, const Loc& loc);
void WriteUint64Attr(hid_t obj, const std::string& name, uint64_t value, const Loc& loc);
void WriteBoolAttr(hid_t obj, const std::string& name, bool value, const Loc& loc);
void WriteDoubleArrayAttr(hid_t obj, const std::string& name, const std::vector<double>& values, const Loc& loc);
void WriteInt64ArrayAttr(hid_t obj, const std::string& name, const std::vector<int64_t>& values, const Loc& loc);

// Readers accept variable- and fixed-length strings (h5py writes either).
std::vector<std::string> ReadStringArrayAttr(hid_t obj, const std::string& name, const Loc& loc,
                                             std::vector<hsize_t>* dims = nullptr);
std::string ReadStringAttr(hid_t obj, const std::string& name, const Loc& loc);
int64_t ReadInt64Attr(hid_t obj, const std::string& name, const Loc& loc);
uint64_t ReadUint64Attr(hid_t obj, const std::string& name, const Loc& loc);
bool ReadBoolAttr(hid_t obj, const std::string& name, const Loc& loc);
// One-dimensional numeric attributes of `size` elements (any stored integer/float width).
std::vector<double> ReadDoubleArrayAttr(hid_t obj, const std::string& name, size_t size, const Loc& loc);
std::vector<int64_t> ReadInt64ArrayAttr(hid_t obj, const std::string& name, size_t size, const Loc& loc);

// A whole, fixed-size dataset of `dims` (no chunking): written in one call, read back after
// checking its element class/size and shape; `mem_type` is the native type of `data`.
void WriteArray(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data, const Loc& loc);
// Reads `name` into `data` (product(dims) elements of mem_type) after checking the shape is
// exactly `dims` and the stored type's class and size match `file_type`'s.
void ReadArray(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type, const std::vector<hsize_t>& dims,
               void* data, const Loc& loc);

// h5py's bool: an int8 enum {FALSE = 0, TRUE = 1}.
Handle BoolType();
Handle VlenStringType();

}  // namespace tts::dataset::h5
