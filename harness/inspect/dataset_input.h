#pragma once
// What the dataset tools (info, video, graph) share: a bad input file as one error type, the
// collection's frame period, and choosing a demo by name.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "harness/dataset/dataset_reader.h"

namespace tts::inspect {

// A dataset file the tools cannot use: missing, not HDF5, truncated, corrupt or inconsistent.
// The message is one line naming the file and, where known, the dataset path
// ("FILE: /data/demo_2/obs/third_person_rgb: cannot read frame 5 (hdf5: ...)"). The CLI maps it
// to exit code 2 (bad input); errors writing the tools' own outputs are not of this type.
class DatasetInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs fn() (a read from the dataset at `path`) and rethrows any std::exception it throws as a
// DatasetInputError, prefixed with `path` (and `where`, a dataset path) if the message does
// not already name the file.
template <typename Fn>
auto GuardRead(const std::string& path, const std::string& where, Fn&& fn) -> decltype(fn());

// DatasetReader(path), its errors as DatasetInputError.
dataset::DatasetReader OpenDataset(const std::string& path);

// Control rate of the harness, Hz: a collection records every k-th control step, so its frame
// period is k / kControlRateHz seconds.
inline constexpr double kControlRateHz = 15.0;

// "collection": {"record_every": k} of /data@env_args, if it is there and a positive integer;
// nullopt otherwise (also when env_args is not JSON).
std::optional<int> RecordEvery(const std::string& env_args_json);

// The demo named "K" or "demo_K"; DatasetInputError naming the file and the demos it has.
const dataset::DemoInfo& FindDemo(const dataset::DatasetReader& reader, const std::string& which);

// "demo_0 .. demo_29" (runs of consecutive K collapsed), "none" when empty.
std::string DemoNames(const std::vector<dataset::DemoInfo>& demos);

// Implementation.
[[noreturn]] void RethrowAsInputError(const std::string& path, const std::string& where);

template <typename Fn>
auto GuardRead(const std::string& path, const std::string& where, Fn&& fn) -> decltype(fn()) {
  try {
    return std::forward<Fn>(fn)();
  } catch (...) {
    RethrowAsInputError(path, where);
  }
}

}  // namespace tts::inspect
