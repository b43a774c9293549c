#include "harness/dataset/h5_filters.h"

#include <string>

namespace tts::dataset::h5 {
namespace {

// The scale-offset filter's parameters as libhdf5 1.10 stores them (H5Zscaleoffset.c): the
// decoder reads the element count, class, size, sign and byte order from here, not from the type.
constexpr int kSoNelmts = 2;
constexpr int kSoClass = 3;  // 0 integer, 1 float
constexpr int kSoSize = 4;
constexpr int kSoSign = 5;   // integers: 0 unsigned, 1 signed
constexpr int kSoOrder = 6;  // 0 little-endian, 1 big-endian
constexpr size_t kSoParams = 8;
constexpr size_t kMaxParams = 32;

}  // namespace

void CheckFilters(hid_t ds, const Loc& loc) {
  Handle dcpl = Check(H5Dget_create_plist(ds), H5Pclose, loc, "cannot get creation properties");
  const int n = H5Pget_nfilters(dcpl.get());
  if (n < 0) Fail(loc.file, loc.path, "cannot read the filter pipeline");
  if (n == 0) return;
  auto refuse = [&](const std::string& what) {
    Fail(loc.file, loc.path, "filter pipeline not one the writer makes (deflate, shuffle, scale-offset): " + what);
  };
  if (n > 3) refuse(std::to_string(n) + " filters");
  if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED) refuse("filters on a dataset that is not chunked");
  hsize_t chunk[H5S_MAX_RANK];
  const int rank = H5Pget_chunk(dcpl.get(), H5S_MAX_RANK, chunk);
  if (rank <= 0) refuse("no chunk shape");
  unsigned long long chunk_values = 1;
  for (int i = 0; i < rank; ++i) chunk_values *= chunk[i];
  Handle type = Check(H5Dget_type(ds), H5Tclose, loc, "cannot get type");
  const H5T_class_t cls = H5Tget_class(type.get());
  const size_t size = H5Tget_size(type.get());
  const H5T_order_t order = H5Tget_order(type.get());
  bool seen[3] = {false, false, false};
  for (int i = 0; i < n; ++i) {
    unsigned flags = 0;
    size_t nparams = kMaxParams;
    unsigned params[kMaxParams] = {};
    unsigned config = 0;
    const H5Z_filter_t id = H5Pget_filter2(dcpl.get(), static_cast<unsigned>(i), &flags, &nparams, params, 0,
                                           nullptr, &config);
    const std::string which = "filter " + std::to_string(i) + " (id " + std::to_string(id) + ")";
    const int slot = id == H5Z_FILTER_DEFLATE ? 0 : id == H5Z_FILTER_SHUFFLE ? 1 : id == H5Z_FILTER_SCALEOFFSET ? 2 : -1;
    if (slot < 0) refuse(which + ", not one of them");
    if (seen[slot]) refuse(which + " twice");
    seen[slot] = true;
    if (id == H5Z_FILTER_SHUFFLE && (nparams < 1 || params[0] != size))
      refuse(which + ": shuffle's element size is not the type's " + std::to_string(size) + " bytes");
    if (id != H5Z_FILTER_SCALEOFFSET) continue;
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) refuse(which + ": scale-offset on a type that is not a number");
    const unsigned want_class = cls == H5T_FLOAT ? 1 : 0;
    const bool sign_ok = cls != H5T_INTEGER || params[kSoSign] == (H5Tget_sign(type.get()) == H5T_SGN_2 ? 1u : 0u);
    const unsigned want_order = order == H5T_ORDER_BE ? 1 : 0;
    if (nparams < kSoParams || params[kSoNelmts] != chunk_values || params[kSoClass] != want_class ||
        params[kSoSize] != size || !sign_ok || params[kSoOrder] != want_order)
      refuse(which + ", scale-offset: its stored element count, class, size, sign or byte order disagree with "
                     "the chunk's " + std::to_string(chunk_values) + " values of " + std::to_string(size) + " bytes");
  }
}

}  // namespace tts::dataset::h5
