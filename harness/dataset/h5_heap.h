#pragma once
// Internal to tts_dataset: variable-length strings read without letting libhdf5 follow their
// global heap IDs. libhdf5 1.10 (Debian 12's) trusts both the IDs and the heap collections they
// point into: a corrupt object index or object size makes it crash, read out of bounds or loop
// forever (found by fuzz/dataset_fuzzer.cc). Here a vlen string is read in its stored form (a
// length and a heap ID, through a no-op conversion to RawVlenType()), and its bytes are looked
// up in a collection that is read and checked first. Files with 8-byte addresses and lengths
// only (h5::OpenForReading refuses others).

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "harness/dataset/h5_util.h"

namespace tts::dataset::h5 {

// A vlen string as stored: 4-byte length, 8-byte collection address, 4-byte object index.
struct RawVlen {
  uint8_t bytes[16];
};

// The memory type to read vlen strings (alone or as compound members) as RawVlen.
Handle RawVlenType();

// The strings the IDs name, from the file `obj` is in. Throws std::runtime_error (Fail, at
// `loc`) when a collection or an ID is malformed.
std::vector<std::string> ResolveVlenStrings(hid_t obj, const std::vector<RawVlen>& ids, const Loc& loc);

// Why the bytes of a global heap collection (`size` bytes, as long as its header says) cannot
// be used, or "" if every object header and object lies inside it and each moves forward.
std::string GlobalHeapProblem(const uint8_t* data, size_t size);

}  // namespace tts::dataset::h5
