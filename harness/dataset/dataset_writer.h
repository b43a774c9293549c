#pragma once
// Writes demonstrations to an HDF5 file in the robomimic/LIBERO layout of docs/dataset.md.
//
// Frames stream to disk as they come (extendible, chunked datasets), so a long demo never
// sits in memory. A demo is all-or-nothing: it is written as data/demo_K.partial and renamed
// to data/demo_K by EndDemo, so a killed collection leaves no half demo visible (readers skip
// *.partial; reopening with kAppend deletes them). Not thread-safe (nor is serial HDF5).

#include <memory>
#include <string>
#include <vector>

#include "harness/dataset/dataset_types.h"

namespace tts::dataset {

class DatasetWriter {
 public:
  enum class Mode {
    kTruncate,  // create the file, replacing any existing one
    kAppend,    // open an existing file (or create it) and add demos after the last one
  };

  // env_args_json: the resolved environment config, stored verbatim on /data. Throws
  // std::runtime_error naming the file when it cannot be created or opened.
  DatasetWriter(const std::string& path, const std::string& env_args_json, Mode mode = Mode::kTruncate);
  ~DatasetWriter();  // Close(), swallowing errors
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  // Starts demo_K (K = number of demos so far in the file) and returns K. Throws
  // std::logic_error if a demo is already open, std::invalid_argument on a bad spec.
  int BeginDemo(const DemoSpec& spec);
  // Appends one frame to the open demo. The sample must match the spec (image sizes, object
  // and pair counts, codes in the vocabulary, action present iff robot), else
  // std::invalid_argument and nothing is written.
  void AppendFrame(const Sample& sample);
  // Writes the transitions and their point tracks (SegmentTracks::transition indexes
  // `transitions`; a transition may have none), renames demo_K.partial -> demo_K, updates
  // /data's counts and flushes. Throws std::logic_error if the demo has no frames,
  // std::invalid_argument (writing nothing) on frames outside the demo or tracks whose shape
  // does not match their segment.
  void EndDemo(const std::vector<Transition>& transitions, const std::vector<SegmentTracks>& tracks = {});
  // Deletes the open demo (e.g. a failed expert run).
  void AbortDemo();

  // Copies demo `demo_name` of another dataset file (e.g. one written by a collection worker)
  // into this one as the next demo_K, setting its @annotated; all-or-nothing like EndDemo.
  // Returns K. Throws std::runtime_error naming the source on a missing or unreadable demo.
  int AppendDemoFrom(const std::string& source_path, const std::string& demo_name, bool annotated);

  // An int64 attribute on /data for the caller's bookkeeping (e.g. a collection's attempts);
  // written and flushed at once.
  void SetDataAttr(const std::string& name, int64_t value);

  // Aborts any open demo, writes /data's attributes and closes the file. Idempotent.
  void Close();

  int num_demos() const;  // finished demos in the file
  bool demo_open() const;
  int frames_in_open_demo() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::dataset
