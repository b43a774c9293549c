#include "harness/dataset/h5_util.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "harness/dataset/h5_filters.h"
#include "harness/dataset/h5_heap.h"

namespace tts::dataset::h5 {

void SilenceHdf5Errors() {
  static std::once_flag once;
  std::call_once(once, [] {
    H5open();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

namespace {
herr_t KeepInnermost(unsigned n, const H5E_error2_t* err, void* data) {
  // Walked H5E_WALK_UPWARD: n == 0 is the innermost frame, the root cause.
  if (n == 0 && err->desc != nullptr) {
    auto* out = static_cast<std::string*>(data);
    *out = std::string(err->func_name ? err->func_name : "") + ": " + err->desc;
  }
  return 0;
}
}  // namespace

std::string LastHdf5Error() {
  std::string msg;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, KeepInnermost, &msg);
  return msg;
}

void Fail(const std::string& file, const std::string& path, const std::string& what) {
  std::string msg = file + ": " + (path.empty() ? "/" : path) + ": " + what;
  const std::string detail = LastHdf5Error();
  if (!detail.empty()) msg += " (hdf5: " + detail + ")";
  H5Eclear2(H5E_DEFAULT);
  throw std::runtime_error(msg);
}

Handle Check(hid_t id, Handle::Closer close, const Loc& loc, const char* what) {
  if (id < 0) Fail(loc.file, loc.path, what);
  return Handle(id, close);
}

Handle OpenForReading(const std::string& path) {
  const Loc root{path, "/"};
  Handle file =
      Check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, root, "cannot open (truncated or corrupt?)");
  const Handle fcpl = Check(H5Fget_create_plist(file.get()), H5Pclose, root, "cannot get the file's properties");
  size_t sizeof_addr = 0, sizeof_size = 0;
  CheckStatus(H5Pget_sizes(fcpl.get(), &sizeof_addr, &sizeof_size), root, "cannot get the file's sizes");
  if (sizeof_addr != 8 || sizeof_size != 8)
    Fail(path, "/", "addresses of " + std::to_string(sizeof_addr) + " and lengths of " + std::to_string(sizeof_size) +
                        " bytes, expected 8 and 8 (as the writer writes)");
  return file;
}

void CheckStatus(herr_t status, const Loc& loc, const char* what) {
  if (status < 0) Fail(loc.file, loc.path, what);
}

bool LinkExists(hid_t parent, const std::string& name) {
  const htri_t e = H5Lexists(parent, name.c_str(), H5P_DEFAULT);
  H5Eclear2(H5E_DEFAULT);
  return e > 0;
}

bool AttrExists(hid_t obj, const std::string& name) {
  const htri_t e = H5Aexists(obj, name.c_str());
  H5Eclear2(H5E_DEFAULT);
  return e > 0;
}

namespace {
herr_t CollectName(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> ListLinks(hid_t group, const Loc& loc) {
  std::vector<std::string> names;
  CheckStatus(H5Literate(group, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, CollectName, &names), loc,
              "cannot list the group");
  return names;
}

int ParseDemoName(const std::string& name, bool* partial) {
  *partial = false;
  if (name.rfind("demo_", 0) != 0) return -1;
  std::string rest = name.substr(5);
  const std::string suffix = ".partial";
  if (rest.size() > suffix.size() && rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) == 0) {
    *partial = true;
    rest.resize(rest.size() - suffix.size());
  }
  // At most 9 digits: std::stoi cannot overflow.
  if (rest.empty() || rest.size() > 9 || !std::all_of(rest.begin(), rest.end(), ::isdigit)) return -1;
  return std::stoi(rest);
}

std::string DemoName(int k, bool partial) { return "demo_" + std::to_string(k) + (partial ? ".partial" : ""); }

Handle OpenGroup(hid_t parent, const std::string& name, const Loc& loc) {
  const Loc here{loc.file, loc.path + "/" + name};
  if (!LinkExists(parent, name)) Fail(here.file, here.path, "missing group");
  return Check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, here, "cannot open group");
}

Handle OpenDataset(hid_t parent, const std::string& name, const Loc& loc) {
  const Loc here{loc.file, loc.path + "/" + name};
  if (!LinkExists(parent, name)) Fail(here.file, here.path, "missing dataset");
  Handle ds = Check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, here, "cannot open dataset");
  CheckFilters(ds.get(), here);
  return ds;
}

Handle BoolType() {
  hid_t t = H5Tenum_create(H5T_NATIVE_INT8);
  int8_t v = 0;
  H5Tenum_insert(t, "FALSE", &v);
  v = 1;
  H5Tenum_insert(t, "TRUE", &v);
  return Handle(t, H5Tclose);
}

Handle VlenStringType() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return Handle(t, H5Tclose);
}

namespace {
Loc AttrLoc(const Loc& loc, const std::string& name) { return {loc.file, loc.path + "@" + name}; }

void DeleteIfExists(hid_t obj, const std::string& name, const Loc& loc) {
  if (AttrExists(obj, name)) CheckStatus(H5Adelete(obj, name.c_str()), loc, "cannot replace attribute");
}

void WriteAttr(hid_t obj, const std::string& name, hid_t type, hid_t space, const void* data, const Loc& loc) {
  const Loc here = AttrLoc(loc, name);
  DeleteIfExists(obj, name, here);
  Handle a = Check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, here,
                   "cannot create attribute");
  CheckStatus(H5Awrite(a.get(), type, data), here, "cannot write attribute");
}

void WriteScalarAttr(hid_t obj, const std::string& name, hid_t type, const void* data, const Loc& loc) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  WriteAttr(obj, name, type, space.get(), data, loc);
}

// Opens an attribute and checks it holds exactly one element of the given class.
Handle OpenAttr(hid_t obj, const std::string& name, const Loc& loc) {
  const Loc here = AttrLoc(loc, name);
  if (!AttrExists(obj, name)) Fail(here.file, here.path, "missing attribute");
  return Check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, here, "cannot open attribute");
}

void ReadScalarAttr(hid_t obj, const std::string& name, H5T_class_t cls, hid_t mem_type, void* out, const Loc& loc) {
  const Loc here = AttrLoc(loc, name);
  Handle a = OpenAttr(obj, name, loc);
  Handle type = Check(H5Aget_type(a.get()), H5Tclose, here, "cannot get attribute type");
  if (H5Tget_class(type.get()) != cls) Fail(here.file, here.path, "attribute has the wrong type");
  Handle space = Check(H5Aget_space(a.get()), H5Sclose, here, "cannot get attribute space");
  if (H5Sget_simple_extent_npoints(space.get()) != 1) Fail(here.file, here.path, "expected a scalar attribute");
  CheckStatus(H5Aread(a.get(), mem_type, out), here, "cannot read attribute");
}
}  // namespace

void WriteStringAttr(hid_t obj, const std::string& name, const std::string& value, const Loc& loc) {
  Handle type = VlenStringType();
  const char* p = value.c_str();
  WriteScalarAttr(obj, name, type.get(), &p, loc);
}

void WriteStringArrayAttr(hid_t obj, const std::string& name, const std::vector<std::string>& values,
                          const std::vector<hsize_t>& dims, const Loc& loc) {
  Handle type = VlenStringType();
  std::vector<const char*> ptrs;
  ptrs.reserve(values.size());
  for (const auto& v : values) ptrs.push_back(v.c_str());
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  WriteAttr(obj, name, type.get(), space.get(), ptrs.empty() ? nullptr : ptrs.data(), loc);
}

void WriteInt64Attr(hid_t obj, const std::string& name, int64_t value, const Loc& loc) {
  WriteScalarAttr(obj, name, H5T_NATIVE_INT64, &value, loc);
}

void WriteUint64Attr(hid_t obj, const std::string& name, uint64_t value, const Loc& loc) {
  WriteScalarAttr(obj, name, H5T_NATIVE_UINT64, &value, loc);
}

void WriteBoolAttr(hid_t obj, const std::string& name, bool value, const Loc& loc) {
  Handle type = BoolType();
  const int8_t v = value ? 1 : 0;
  WriteScalarAttr(obj, name, type.get(), &v, loc);
}

std::vector<std::string> ReadStringArrayAttr(hid_t obj, const std::string& name, const Loc& loc,
                                             std::vector<hsize_t>* dims) {
  const Loc here = AttrLoc(loc, name);
  Handle a = OpenAttr(obj, name, loc);
  Handle type = Check(H5Aget_type(a.get()), H5Tclose, here, "cannot get attribute type");
  if (H5Tget_class(type.get()) != H5T_STRING) Fail(here.file, here.path, "expected a string attribute");
  Handle space = Check(H5Aget_space(a.get()), H5Sclose, here, "cannot get attribute space");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) Fail(here.file, here.path, "cannot get attribute rank");
  std::vector<hsize_t> d(static_cast<size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
  if (dims != nullptr) *dims = d;
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) Fail(here.file, here.path, "cannot get attribute size");
  std::vector<std::string> out;
  if (n == 0) return out;
  out.reserve(static_cast<size_t>(n));
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem = RawVlenType();
    std::vector<RawVlen> ids(static_cast<size_t>(n));
    CheckStatus(H5Aread(a.get(), mem.get(), ids.data()), here, "cannot read attribute");
    out = ResolveVlenStrings(a.get(), ids, here);
  } else {
    const size_t len = H5Tget_size(type.get());
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), len);
    std::vector<char> buf(len * static_cast<size_t>(n));
    CheckStatus(H5Aread(a.get(), mem.get(), buf.data()), here, "cannot read attribute");
    for (hssize_t i = 0; i < n; ++i) {
      const char* s = buf.data() + i * len;
      out.emplace_back(s, strnlen(s, len));
    }
  }
  return out;
}

std::string ReadStringAttr(hid_t obj, const std::string& name, const Loc& loc) {
  auto v = ReadStringArrayAttr(obj, name, loc);
  if (v.size() != 1) Fail(loc.file, loc.path + "@" + name, "expected a scalar string attribute");
  return v[0];
}

int64_t ReadInt64Attr(hid_t obj, const std::string& name, const Loc& loc) {
  int64_t v = 0;
  ReadScalarAttr(obj, name, H5T_INTEGER, H5T_NATIVE_INT64, &v, loc);
  return v;
}

uint64_t ReadUint64Attr(hid_t obj, const std::string& name, const Loc& loc) {
  uint64_t v = 0;
  ReadScalarAttr(obj, name, H5T_INTEGER, H5T_NATIVE_UINT64, &v, loc);
  return v;
}

bool ReadBoolAttr(hid_t obj, const std::string& name, const Loc& loc) {
  const Loc here = AttrLoc(loc, name);
  Handle a = OpenAttr(obj, name, loc);
  Handle type = Check(H5Aget_type(a.get()), H5Tclose, here, "cannot get attribute type");
  int8_t v = 0;
  if (H5Tget_class(type.get()) == H5T_ENUM) {
    Handle mem = BoolType();
    CheckStatus(H5Aread(a.get(), mem.get(), &v), here, "cannot read attribute");
  } else if (H5Tget_class(type.get()) == H5T_INTEGER) {
    CheckStatus(H5Aread(a.get(), H5T_NATIVE_INT8, &v), here, "cannot read attribute");
  } else {
    Fail(here.file, here.path, "expected a bool attribute");
  }
  return v != 0;
}

void WriteDoubleArrayAttr(hid_t obj, const std::string& name, const std::vector<double>& values, const Loc& loc) {
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  WriteAttr(obj, name, H5T_IEEE_F64LE, space.get(), values.data(), loc);
}

void WriteInt64ArrayAttr(hid_t obj, const std::string& name, const std::vector<int64_t>& values, const Loc& loc) {
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  WriteAttr(obj, name, H5T_STD_I64LE, space.get(), values.data(), loc);
}

namespace {
// Opens a one-dimensional numeric attribute of exactly `size` elements.
Handle OpenNumericArrayAttr(hid_t obj, const std::string& name, size_t size, const Loc& loc) {
  const Loc here = AttrLoc(loc, name);
  Handle a = OpenAttr(obj, name, loc);
  Handle type = Check(H5Aget_type(a.get()), H5Tclose, here, "cannot get attribute type");
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) Fail(here.file, here.path, "expected a numeric attribute");
  Handle space = Check(H5Aget_space(a.get()), H5Sclose, here, "cannot get attribute space");
  if (H5Sget_simple_extent_npoints(space.get()) != static_cast<hssize_t>(size))
    Fail(here.file, here.path, "expected " + std::to_string(size) + " values");
  return a;
}
}  // namespace

std::vector<double> ReadDoubleArrayAttr(hid_t obj, const std::string& name, size_t size, const Loc& loc) {
  Handle a = OpenNumericArrayAttr(obj, name, size, loc);
  std::vector<double> out(size);
  if (size > 0)
    CheckStatus(H5Aread(a.get(), H5T_NATIVE_DOUBLE, out.data()), AttrLoc(loc, name), "cannot read attribute");
  return out;
}

std::vector<int64_t> ReadInt64ArrayAttr(hid_t obj, const std::string& name, size_t size, const Loc& loc) {
  Handle a = OpenNumericArrayAttr(obj, name, size, loc);
  std::vector<int64_t> out(size);
  if (size > 0)
    CheckStatus(H5Aread(a.get(), H5T_NATIVE_INT64, out.data()), AttrLoc(loc, name), "cannot read attribute");
  return out;
}

void WriteArray(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data, const Loc& loc) {
  const Loc here{loc.file, loc.path + "/" + name};
  Handle space = Check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, here,
                       "cannot create dataspace");
  Handle ds = Check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose, here, "cannot create dataset");
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  if (n > 0)
    CheckStatus(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), here, "cannot write dataset");
}

void ReadArray(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type, const std::vector<hsize_t>& dims,
               void* data, const Loc& loc) {
  const Loc here{loc.file, loc.path + "/" + name};
  Handle ds = OpenDataset(parent, name, loc);
  Handle type = Check(H5Dget_type(ds.get()), H5Tclose, here, "cannot get type");
  const H5T_class_t want = H5Tget_class(file_type);
  const H5T_class_t got = H5Tget_class(type.get());
  // A bool is stored as an int8 enum; accept a plain int8 too.
  const bool class_ok = got == want || (want == H5T_ENUM && got == H5T_INTEGER);
  if (!class_ok || H5Tget_size(type.get()) != H5Tget_size(file_type)) Fail(here.file, here.path, "wrong element type");
  Handle space = Check(H5Dget_space(ds.get()), H5Sclose, here, "cannot get dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> got_dims(rank > 0 ? static_cast<size_t>(rank) : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), got_dims.data(), nullptr);
  if (got_dims != dims) {
    std::string w, g;
    for (hsize_t d : dims) w += (w.empty() ? "" : ", ") + std::to_string(d);
    for (hsize_t d : got_dims) g += (g.empty() ? "" : ", ") + std::to_string(d);
    Fail(here.file, here.path, "wrong shape: expected (" + w + "), got (" + g + ")");
  }
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  if (want == H5T_ENUM && got == H5T_INTEGER) mem_type = H5T_NATIVE_INT8;  // HDF5 converts no int -> enum
  if (n > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    Fail(here.file, here.path, "cannot read dataset");
}

}  // namespace tts::dataset::h5
