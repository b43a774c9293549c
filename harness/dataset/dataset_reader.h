#pragma once
// Reads a dataset written by DatasetWriter (docs/dataset.md) without loading it whole: Open
// lists the demos and checks every dataset's type and shape; ReadSample reads one frame of
// every dataset by hyperslab. Every failure (missing file, not HDF5, truncated or corrupt file,
// missing dataset, wrong shape or type) is a std::runtime_error naming the file and the
// dataset path. Not thread-safe (nor is serial HDF5): one reader per thread.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/dataset/dataset_types.h"

namespace tts::dataset {

class DatasetReader {
 public:
  explicit DatasetReader(const std::string& path);
  ~DatasetReader();
  DatasetReader(DatasetReader&&) noexcept;
  DatasetReader& operator=(DatasetReader&&) noexcept;

  const std::string& path() const;
  int format_version() const;
  const std::string& env_args_json() const;
  // Finished demos in order of K; *.partial groups are not listed.
  const std::vector<DemoInfo>& demos() const;
  // By name ("demo_3"); throws std::runtime_error if absent.
  const DemoInfo& demo(const std::string& name) const;

  // An int64 attribute of /data (a collection's bookkeeping), if present.
  std::optional<int64_t> DataAttr(const std::string& name) const;

  // Frame t (0 <= t < num_samples) of a listed demo; throws std::out_of_range on a bad t.
  Sample ReadSample(const DemoInfo& demo, int t) const;
  void ReadSample(const DemoInfo& demo, int t, Sample* out) const;  // reuses out's buffers
  // The point tracks of a demo's transitions (those that have them), in transition order.
  std::vector<SegmentTracks> ReadTracks(const DemoInfo& demo) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::dataset
