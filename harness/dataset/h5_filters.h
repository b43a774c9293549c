#pragma once
// Internal to tts_dataset: the filter pipelines the reader lets libhdf5 decode. libhdf5 1.10
// (Debian 12's) trusts a chunked dataset's filter parameters: a scale-offset filter whose stored
// element size disagrees with the dataset's type makes its decoder write past its buffer
// (fuzz/dataset_fuzzer.cc found it; fuzz/corpus/dataset/crash-filter-scaleoffset-size.h5). So before a
// dataset is read, its pipeline is checked against what dataset_writer.cc writes and against the
// dataset's own type and chunk shape; anything else is refused with its file and path.

#include <hdf5.h>

#include "harness/dataset/h5_util.h"

namespace tts::dataset::h5 {

// Throws std::runtime_error (Fail, at `loc`) unless every filter of `ds` is deflate, shuffle or
// scale-offset (each at most once) with parameters consistent with the dataset: shuffle's element
// size the type's, scale-offset's element count the chunk's and its class, size, sign and byte
// order the type's.
void CheckFilters(hid_t ds, const Loc& loc);

}  // namespace tts::dataset::h5
