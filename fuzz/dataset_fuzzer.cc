// libFuzzer target: bytes as an HDF5 dataset file, opened with dataset::DatasetReader (which
// takes a path, so the bytes go to a temporary file first), then everything it offers read:
// the /data attributes, every demo's frames and its point tracks. A refusal is a
// std::runtime_error; anything else (a crash, a sanitizer report, std::out_of_range for a frame
// the reader itself listed, a hang, a runaway allocation) is a finding.

#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "harness/dataset/dataset_reader.h"

namespace {

// Frames read per demo at each end. Every frame would turn a legal but huge demo (an unwritten
// chunked dataset of 10^9 frames reads as fill values) into a time-out that is no bug.
constexpr int kFramesPerEnd = 3;

// Never destroyed, so that the exit handler that removes the file can still name it.
const std::string& TempFile() {
  static const std::string* const path = [] {
    const auto* p = new std::string(
        (std::filesystem::temp_directory_path() / ("tts_dataset_fuzz_" + std::to_string(::getpid()) + ".h5")).string());
    std::atexit([] { std::filesystem::remove(TempFile()); });
    return p;
  }();
  return *path;
}

void ReadEverything(const tts::dataset::DatasetReader& reader) {
  (void)reader.env_args_json();
  (void)reader.DataAttr("attempts");
  tts::dataset::Sample sample;
  for (const tts::dataset::DemoInfo& demo : reader.demos()) {
    const int n = demo.num_samples;
    for (int t = 0; t < std::min(n, kFramesPerEnd); ++t) reader.ReadSample(demo, t, &sample);
    for (int t = std::max(kFramesPerEnd, n - kFramesPerEnd); t < n; ++t) reader.ReadSample(demo, t, &sample);
    (void)reader.ReadTracks(demo);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(TempFile(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();  // the fuzzer's own disk, not the reader
  }
  try {
    const tts::dataset::DatasetReader reader(TempFile());
    ReadEverything(reader);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
