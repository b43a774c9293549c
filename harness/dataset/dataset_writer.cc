#include "harness/dataset/dataset_writer.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "harness/dataset/h5_util.h"

namespace tts::dataset {

using h5::Check;
using h5::CheckStatus;
using h5::Handle;
using h5::Loc;

namespace {

// zlib's default level: on the textured renders it stores 8% less than level 4 (level 9: 1%
// less again at about twice the time; measured on ss_robot demo_0 with h5repack).
constexpr int kImageGzipLevel = 6;
// Depth is stored to 0.1 mm (HDF5's scale-offset filter, decimal scale 4, then gzip without
// shuffle: shuffling the packed integers made depth a third larger): float32 mantissa noise
// makes exact depth compress to no better than ~1/4; 0.1 mm is far below what any consumer of
// the depth needs (the track visibility test allows 5 mm).
constexpr int kDepthDecimals = 4;
constexpr hsize_t kLowDimChunkRows = 256;

// One extendible dataset of shape (T, frame_dims...) growing by one frame per Append.
class Column {
 public:
  Column() = default;
  // image: one chunk per frame, shuffle + gzip; decimals >= 0: lossy scale-offset (floats kept
  // to that many decimal places) + gzip instead.
  Column(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type, std::vector<hsize_t> frame_dims,
         bool image, const Loc& loc, int decimals = -1)
      : mem_type_(mem_type), frame_dims_(std::move(frame_dims)) {
    loc_ = {loc.file, loc.path + "/" + name};
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{image ? 1 : kLowDimChunkRows};
    for (hsize_t d : frame_dims_) {
      dims.push_back(d);
      maxdims.push_back(d);
      chunk.push_back(d);
    }
    const int rank = static_cast<int>(dims.size());
    Handle space =
        Check(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose, loc_, "cannot create dataspace");
    Handle dcpl = Check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, loc_, "cannot create dcpl");
    CheckStatus(H5Pset_chunk(dcpl.get(), rank, chunk.data()), loc_, "cannot set chunking");
    if (decimals >= 0)
      CheckStatus(H5Pset_scaleoffset(dcpl.get(), H5Z_SO_FLOAT_DSCALE, decimals), loc_, "cannot set scale-offset");
    if (image) {
      if (decimals < 0) CheckStatus(H5Pset_shuffle(dcpl.get()), loc_, "cannot set shuffle");
      CheckStatus(H5Pset_deflate(dcpl.get(), kImageGzipLevel), loc_, "cannot set gzip");
    }
    ds_ = Check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                H5Dclose, loc_, "cannot create dataset");
  }

  hid_t id() const { return ds_.get(); }

  void Append(const void* data) {
    std::vector<hsize_t> dims{rows_ + 1}, start{rows_}, count{1};
    for (hsize_t d : frame_dims_) {
      dims.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    CheckStatus(H5Dset_extent(ds_.get(), dims.data()), loc_, "cannot extend dataset");
    Handle fspace = Check(H5Dget_space(ds_.get()), H5Sclose, loc_, "cannot get dataspace");
    CheckStatus(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), loc_,
                "cannot select frame");
    Handle mspace = Check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, loc_,
                          "cannot create memory space");
    CheckStatus(H5Dwrite(ds_.get(), mem_type_, mspace.get(), fspace.get(), H5P_DEFAULT, data), loc_,
                "cannot write frame");
    ++rows_;
  }

 private:
  Handle ds_;
  hid_t mem_type_ = H5I_INVALID_HID;
  std::vector<hsize_t> frame_dims_;
  Loc loc_;
  hsize_t rows_ = 0;
};

template <typename T>
void CheckImage(const T& img, const DemoSpec& spec, const char* what) {
  if (img.width != spec.width || img.height != spec.height) {
    throw std::invalid_argument(std::string("DatasetWriter::AppendFrame: ") + what + ": expected " +
                                std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", got " +
                                std::to_string(img.width) + "x" + std::to_string(img.height));
  }
}

}  // namespace

struct DatasetWriter::Impl {
  std::string path;
  std::string env_args;
  Handle file;
  Handle data;
  int next_index = 0;
  int num_demos = 0;
  int64_t total_samples = 0;

  struct OpenDemo {
    int index = 0;
    std::string partial_name;
    DemoSpec spec;
    Handle group;
    Handle obs;
    Handle states;
    int frames = 0;
    Column tp_rgb, eih_rgb, tp_depth, eih_depth, tp_seg, eih_seg, tp_cam, eih_cam;
    Column joint_pos, joint_vel, tcp_pose, gripper_width, actions, object_poses, relations;
  };
  std::unique_ptr<OpenDemo> demo;

  Loc DataLoc() const { return {path, "/data"}; }

  void WriteDataAttrs() {
    const Loc loc = DataLoc();
    h5::WriteStringAttr(data.get(), "env_args", env_args, loc);
    h5::WriteInt64Attr(data.get(), "format_version", kFormatVersion, loc);
    h5::WriteInt64Attr(data.get(), "num_demos", num_demos, loc);
    h5::WriteInt64Attr(data.get(), "total", total_samples, loc);
  }

  // Makes the finished group data/demo_K.partial visible as data/demo_K, counts it and
  // flushes: the one step that publishes a demo (EndDemo, AppendDemoFrom).
  void Publish(int index, int64_t frames) {
    const std::string partial = h5::DemoName(index, true);
    const std::string final_name = h5::DemoName(index, false);
    CheckStatus(H5Lmove(data.get(), partial.c_str(), data.get(), final_name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                {path, "/data/" + partial}, "cannot rename to demo_K");
    next_index = index + 1;
    ++num_demos;
    total_samples += frames;
    WriteDataAttrs();
    CheckStatus(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), {path, "/"}, "cannot flush");
  }

  void DeleteOpenDemo() {
    if (!demo) return;
    const std::string name = demo->partial_name;
    demo.reset();  // close every id in the group first
    if (h5::LinkExists(data.get(), name)) {
      CheckStatus(H5Ldelete(data.get(), name.c_str(), H5P_DEFAULT), {path, "/data/" + name},
                  "cannot delete partial demo");
    }
  }
};

DatasetWriter::DatasetWriter(const std::string& path, const std::string& env_args_json, Mode mode)
    : impl_(std::make_unique<Impl>()) {
  h5::SilenceHdf5Errors();
  impl_->path = path;
  impl_->env_args = env_args_json;
  const Loc root{path, "/"};
  const bool append = mode == Mode::kAppend && std::filesystem::exists(path);
  if (append) {
    if (H5Fis_hdf5(path.c_str()) <= 0) h5::Fail(path, "/", "not an HDF5 file");
    impl_->file = Check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, root, "cannot open for appending");
  } else {
    impl_->file =
        Check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, root, "cannot create file");
  }
  const hid_t f = impl_->file.get();
  if (h5::LinkExists(f, "data")) {
    impl_->data = h5::OpenGroup(f, "data", {path, ""});
  } else {
    impl_->data = Check(H5Gcreate2(f, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, impl_->DataLoc(),
                        "cannot create group");
  }
  // Find existing demos; drop partial ones left by a killed run.
  for (const auto& n : h5::ListLinks(impl_->data.get(), impl_->DataLoc())) {
    bool partial = false;
    const int k = h5::ParseDemoName(n, &partial);
    if (k < 0) continue;
    if (partial) {
      CheckStatus(H5Ldelete(impl_->data.get(), n.c_str(), H5P_DEFAULT), {path, "/data/" + n},
                  "cannot delete partial demo");
      continue;
    }
    impl_->next_index = std::max(impl_->next_index, k + 1);
    ++impl_->num_demos;
    Handle g = h5::OpenGroup(impl_->data.get(), n, impl_->DataLoc());
    impl_->total_samples += h5::ReadInt64Attr(g.get(), "num_samples", {path, "/data/" + n});
  }
  impl_->WriteDataAttrs();
  H5Fflush(f, H5F_SCOPE_GLOBAL);
}

DatasetWriter::~DatasetWriter() {
  try {
    Close();
  } catch (...) {
    // A destructor must not throw; the demo in progress is lost either way.
  }
}

int DatasetWriter::BeginDemo(const DemoSpec& spec) {
  if (!impl_->file.valid()) throw std::logic_error("DatasetWriter::BeginDemo: writer is closed");
  if (impl_->demo) throw std::logic_error("DatasetWriter::BeginDemo: a demo is already open");
  if (spec.width <= 0 || spec.height <= 0)
    throw std::invalid_argument("DatasetWriter::BeginDemo: image size must be positive");
  if (spec.object_names.empty() || spec.relation_pairs.empty() || spec.relation_vocabulary.empty())
    throw std::invalid_argument(
        "DatasetWriter::BeginDemo: object_names, relation_pairs and relation_vocabulary must not "
        "be empty");
  for (const RelationPair& p : spec.relation_pairs) {
    for (const std::string& n : {p.subject, p.object}) {
      if (std::none_of(spec.instances.begin(), spec.instances.end(), [&](const Instance& i) { return i.name == n; }))
        throw std::invalid_argument("DatasetWriter::BeginDemo: pair instance \"" + n + "\" is not in instances");
    }
  }

  auto d = std::make_unique<Impl::OpenDemo>();
  d->index = impl_->next_index;
  d->partial_name = h5::DemoName(d->index, true);
  d->spec = spec;
  const Loc loc{impl_->path, "/data/" + d->partial_name};
  d->group = Check(H5Gcreate2(impl_->data.get(), d->partial_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Gclose, loc, "cannot create group");
  const hid_t g = d->group.get();
  h5::WriteStringAttr(g, "scenario", spec.scenario, loc);
  h5::WriteUint64Attr(g, "seed", spec.seed, loc);
  h5::WriteStringAttr(g, "embodiment", ToString(spec.embodiment), loc);
  h5::WriteBoolAttr(g, "annotated", spec.annotated, loc);
  h5::WriteInt64Attr(g, "num_samples", 0, loc);

  const Loc obs_loc{loc.file, loc.path + "/obs"};
  d->obs = Check(H5Gcreate2(g, "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, obs_loc, "cannot create group");
  const Loc states_loc{loc.file, loc.path + "/states"};
  d->states = Check(H5Gcreate2(g, "states", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, states_loc,
                    "cannot create group");
  const hsize_t H = spec.height, W = spec.width;
  const hid_t o = d->obs.get();
  d->tp_rgb = Column(o, "third_person_rgb", H5T_STD_U8LE, H5T_NATIVE_UINT8, {H, W, 3}, true, obs_loc);
  d->eih_rgb = Column(o, "eye_in_hand_rgb", H5T_STD_U8LE, H5T_NATIVE_UINT8, {H, W, 3}, true, obs_loc);
  auto intrinsics = [](const robots::Intrinsics& K) { return std::vector<double>{K.fx, K.fy, K.cx, K.cy}; };
  h5::WriteDoubleArrayAttr(d->tp_rgb.id(), "intrinsics", intrinsics(spec.third_person_K),
                           {loc.file, obs_loc.path + "/third_person_rgb"});
  h5::WriteDoubleArrayAttr(d->eih_rgb.id(), "intrinsics", intrinsics(spec.eye_in_hand_K),
                           {loc.file, obs_loc.path + "/eye_in_hand_rgb"});
  d->tp_cam = Column(o, "third_person_camera_pose", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {7}, false, obs_loc);
  d->eih_cam = Column(o, "eye_in_hand_camera_pose", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {7}, false, obs_loc);
  d->tp_depth =
      Column(o, "third_person_depth", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {H, W}, true, obs_loc, kDepthDecimals);
  d->eih_depth =
      Column(o, "eye_in_hand_depth", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {H, W}, true, obs_loc, kDepthDecimals);
  d->tp_seg = Column(o, "third_person_seg", H5T_STD_U16LE, H5T_NATIVE_UINT16, {H, W}, true, obs_loc);
  d->eih_seg = Column(o, "eye_in_hand_seg", H5T_STD_U16LE, H5T_NATIVE_UINT16, {H, W}, true, obs_loc);
  d->joint_pos = Column(o, "joint_pos", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {7}, false, obs_loc);
  d->joint_vel = Column(o, "joint_vel", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {7}, false, obs_loc);
  d->tcp_pose = Column(o, "tcp_pose", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {7}, false, obs_loc);
  d->gripper_width = Column(o, "gripper_width", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, false, obs_loc);
  if (spec.embodiment == Embodiment::kRobot) {
    d->actions = Column(g, "actions", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {8}, false, loc);
  }
  d->object_poses = Column(d->states.get(), "object_poses", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                           {spec.object_names.size(), 7}, false, states_loc);
  h5::WriteStringArrayAttr(d->object_poses.id(), "object_names", spec.object_names, {spec.object_names.size()},
                           {loc.file, states_loc.path + "/object_poses"});
  d->relations = Column(g, "relations", H5T_STD_I32LE, H5T_NATIVE_INT32, {spec.relation_pairs.size()}, false, loc);
  std::vector<std::string> pairs;
  for (const auto& p : spec.relation_pairs) {
    pairs.push_back(p.subject);
    pairs.push_back(p.object);
  }
  const Loc rel_loc{loc.file, loc.path + "/relations"};
  h5::WriteStringArrayAttr(d->relations.id(), "pairs", pairs, {spec.relation_pairs.size(), 2}, rel_loc);
  h5::WriteStringArrayAttr(d->relations.id(), "vocabulary", spec.relation_vocabulary, {spec.relation_vocabulary.size()},
                           rel_loc);
  std::vector<std::string> instance_names;
  std::vector<int64_t> instance_ids;
  for (const Instance& i : spec.instances) {
    instance_names.push_back(i.name);
    instance_ids.push_back(i.seg_id);
  }
  h5::WriteStringArrayAttr(d->relations.id(), "instances", instance_names, {instance_names.size()}, rel_loc);
  h5::WriteInt64ArrayAttr(d->relations.id(), "instance_seg_ids", instance_ids, rel_loc);
  impl_->demo = std::move(d);
  return impl_->demo->index;
}

void DatasetWriter::AppendFrame(const Sample& s) {
  if (!impl_->demo) throw std::logic_error("DatasetWriter::AppendFrame: no demo is open");
  Impl::OpenDemo& d = *impl_->demo;
  const DemoSpec& spec = d.spec;
  // Validate everything before writing anything, so the columns never go ragged.
  auto check_size = [&](size_t got, size_t want, const char* what) {
    if (got != want)
      throw std::invalid_argument(std::string("DatasetWriter::AppendFrame: ") + what + ": expected " +
                                  std::to_string(want) + " values, got " + std::to_string(got));
  };
  const size_t px = static_cast<size_t>(spec.width) * spec.height;
  for (const ViewImages* v : {&s.third_person, &s.eye_in_hand}) {
    CheckImage(v->rgb, spec, "rgb");
    CheckImage(v->depth_m, spec, "depth");
    CheckImage(v->segmentation, spec, "segmentation");
    check_size(v->rgb.data.size(), px * 3, "rgb");
    check_size(v->depth_m.data.size(), px, "depth");
    check_size(v->segmentation.data.size(), px, "segmentation");
  }
  check_size(s.world_T_objects.size(), spec.object_names.size(), "world_T_objects");
  check_size(s.relations.size(), spec.relation_pairs.size(), "relations");
  for (int code : s.relations) {
    if (code < 0 || code >= static_cast<int>(spec.relation_vocabulary.size()))
      throw std::invalid_argument("DatasetWriter::AppendFrame: relation code " + std::to_string(code) +
                                  " outside the vocabulary of " + std::to_string(spec.relation_vocabulary.size()));
  }
  const bool robot = spec.embodiment == Embodiment::kRobot;
  if (s.action.has_value() != robot)
    throw std::invalid_argument(robot ? "DatasetWriter::AppendFrame: a robot demo needs an action"
                                      : "DatasetWriter::AppendFrame: a human demo has no action");

  d.tp_rgb.Append(s.third_person.rgb.data.data());
  d.eih_rgb.Append(s.eye_in_hand.rgb.data.data());
  d.tp_depth.Append(s.third_person.depth_m.data.data());
  d.eih_depth.Append(s.eye_in_hand.depth_m.data.data());
  d.tp_seg.Append(s.third_person.segmentation.data.data());
  d.eih_seg.Append(s.eye_in_hand.segmentation.data.data());
  const Eigen::Matrix<double, 7, 1> tp_cam = PoseToVector(s.third_person.world_T_cam);
  const Eigen::Matrix<double, 7, 1> eih_cam = PoseToVector(s.eye_in_hand.world_T_cam);
  d.tp_cam.Append(tp_cam.data());
  d.eih_cam.Append(eih_cam.data());
  d.joint_pos.Append(s.joint_pos_rad.data());
  d.joint_vel.Append(s.joint_vel_radps.data());
  const Eigen::Matrix<double, 7, 1> tcp = PoseToVector(s.base_T_tcp);
  d.tcp_pose.Append(tcp.data());
  d.gripper_width.Append(&s.gripper_width_m);
  if (robot) {
    Eigen::Matrix<double, 8, 1> a;
    a << PoseToVector(s.action->base_T_tcp_target), s.action->gripper_width_m;
    d.actions.Append(a.data());
  }
  std::vector<double> poses;
  poses.reserve(s.world_T_objects.size() * 7);
  for (const auto& T : s.world_T_objects) {
    const auto v = PoseToVector(T);
    poses.insert(poses.end(), v.data(), v.data() + 7);
  }
  d.object_poses.Append(poses.data());
  std::vector<int32_t> rel(s.relations.begin(), s.relations.end());
  d.relations.Append(rel.data());
  ++d.frames;
}

namespace {

void CheckTracks(const ViewTracks& v, int frames, const std::string& what) {
  const size_t L = static_cast<size_t>(v.frames), Q = static_cast<size_t>(v.points);
  const bool ok = v.frames == frames && v.points >= 0 && v.instance.size() == Q && v.gt_uv.size() == L * Q * 2 &&
                  v.lk_uv.size() == L * Q * 2 && v.gt_visible.size() == L * Q && v.lk_tracked.size() == L * Q;
  if (!ok)
    throw std::invalid_argument("DatasetWriter::EndDemo: " + what + ": tracks must have " + std::to_string(frames) +
                                " frames and consistent (L, Q) arrays");
}

void WriteViewTracks(hid_t segment, const std::string& view, const ViewTracks& v, const Loc& loc) {
  const Loc here{loc.file, loc.path + "/" + view};
  Handle g = Check(H5Gcreate2(segment, view.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, here,
                   "cannot create group");
  const hsize_t L = v.frames, Q = v.points;
  Handle b = h5::BoolType();
  h5::WriteArray(g.get(), "instance", H5T_STD_I8LE, H5T_NATIVE_INT8, {Q}, v.instance.data(), here);
  h5::WriteArray(g.get(), "gt_uv", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {L, Q, 2}, v.gt_uv.data(), here);
  h5::WriteArray(g.get(), "gt_visible", b.get(), b.get(), {L, Q}, v.gt_visible.data(), here);
  h5::WriteArray(g.get(), "lk_uv", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {L, Q, 2}, v.lk_uv.data(), here);
  h5::WriteArray(g.get(), "lk_tracked", b.get(), b.get(), {L, Q}, v.lk_tracked.data(), here);
}

}  // namespace

void DatasetWriter::EndDemo(const std::vector<Transition>& transitions, const std::vector<SegmentTracks>& tracks) {
  if (!impl_->demo) throw std::logic_error("DatasetWriter::EndDemo: no demo is open");
  Impl::OpenDemo& d = *impl_->demo;
  if (d.frames == 0) throw std::logic_error("DatasetWriter::EndDemo: the demo has no frames");
  const Loc loc{impl_->path, "/data/" + d.partial_name};
  for (const auto& t : transitions) {
    if (t.frame_start < 0 || t.frame_end < t.frame_start || t.frame_end >= d.frames)
      throw std::invalid_argument("DatasetWriter::EndDemo: transition frames [" + std::to_string(t.frame_start) + ", " +
                                  std::to_string(t.frame_end) + "] outside the demo's " + std::to_string(d.frames) +
                                  " frames");
  }
  for (const SegmentTracks& st : tracks) {
    if (st.transition < 0 || st.transition >= static_cast<int>(transitions.size()))
      throw std::invalid_argument("DatasetWriter::EndDemo: tracks of transition " + std::to_string(st.transition) +
                                  ", which does not exist");
    const Transition& t = transitions[static_cast<size_t>(st.transition)];
    const int L = t.frame_end - t.frame_start + 1;
    CheckTracks(st.third_person, L, "segment " + std::to_string(st.transition) + " third_person");
    CheckTracks(st.eye_in_hand, L, "segment " + std::to_string(st.transition) + " eye_in_hand");
  }

  // Transitions: a compound table; strings are variable-length UTF-8 (h5py reads them as str).
  struct Row {
    int32_t frame_start, frame_end;
    const char *subject, *relation_from, *relation_to, *object;
  };
  Handle str = h5::VlenStringType();
  Handle row_type(H5Tcreate(H5T_COMPOUND, sizeof(Row)), H5Tclose);
  H5Tinsert(row_type.get(), "frame_start", HOFFSET(Row, frame_start), H5T_NATIVE_INT32);
  H5Tinsert(row_type.get(), "frame_end", HOFFSET(Row, frame_end), H5T_NATIVE_INT32);
  H5Tinsert(row_type.get(), "subject", HOFFSET(Row, subject), str.get());
  H5Tinsert(row_type.get(), "relation_from", HOFFSET(Row, relation_from), str.get());
  H5Tinsert(row_type.get(), "relation_to", HOFFSET(Row, relation_to), str.get());
  H5Tinsert(row_type.get(), "object", HOFFSET(Row, object), str.get());
  std::vector<Row> rows;
  for (const auto& t : transitions) {
    rows.push_back({t.frame_start, t.frame_end, t.subject.c_str(), t.relation_from.c_str(), t.relation_to.c_str(),
                    t.object.c_str()});
  }
  const hsize_t n = rows.size();
  const Loc tloc{loc.file, loc.path + "/transitions"};
  Handle space = Check(H5Screate_simple(1, &n, nullptr), H5Sclose, tloc, "cannot create dataspace");
  Handle ds = Check(
      H5Dcreate2(d.group.get(), "transitions", row_type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, tloc, "cannot create dataset");
  if (n > 0) {
    CheckStatus(H5Dwrite(ds.get(), row_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()), tloc,
                "cannot write dataset");
  }
  ds.Reset();
  const Loc tracks_loc{loc.file, loc.path + "/tracks"};
  Handle tracks_group = Check(H5Gcreate2(d.group.get(), "tracks", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                              tracks_loc, "cannot create group");
  for (const SegmentTracks& st : tracks) {
    const std::string name = "segment_" + std::to_string(st.transition);
    const Loc seg_loc{loc.file, tracks_loc.path + "/" + name};
    Handle seg = Check(H5Gcreate2(tracks_group.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                       seg_loc, "cannot create group");
    WriteViewTracks(seg.get(), "third_person", st.third_person, seg_loc);
    WriteViewTracks(seg.get(), "eye_in_hand", st.eye_in_hand, seg_loc);
  }
  tracks_group.Reset();
  h5::WriteInt64Attr(d.group.get(), "num_samples", d.frames, loc);

  // Publish: close the group's ids, then rename.
  const int frames = d.frames;
  const int index = d.index;
  impl_->demo.reset();
  impl_->Publish(index, frames);
}

int DatasetWriter::AppendDemoFrom(const std::string& source_path, const std::string& demo_name, bool annotated) {
  if (!impl_->file.valid()) throw std::logic_error("DatasetWriter::AppendDemoFrom: writer is closed");
  if (impl_->demo) throw std::logic_error("DatasetWriter::AppendDemoFrom: a demo is open");
  const Loc src_loc{source_path, "/data/" + demo_name};
  if (H5Fis_hdf5(source_path.c_str()) <= 0) h5::Fail(source_path, "/", "not an HDF5 file");
  Handle src = Check(H5Fopen(source_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, {source_path, "/"},
                     "cannot open (truncated or corrupt?)");
  Handle src_data = h5::OpenGroup(src.get(), "data", {source_path, ""});
  if (!h5::LinkExists(src_data.get(), demo_name)) h5::Fail(source_path, src_loc.path, "missing group");
  const int64_t frames = [&] {
    Handle g = h5::OpenGroup(src_data.get(), demo_name, {source_path, "/data"});
    return h5::ReadInt64Attr(g.get(), "num_samples", src_loc);
  }();
  const int index = impl_->next_index;
  const std::string partial = h5::DemoName(index, true);
  const Loc loc{impl_->path, "/data/" + partial};
  CheckStatus(H5Ocopy(src_data.get(), demo_name.c_str(), impl_->data.get(), partial.c_str(), H5P_DEFAULT, H5P_DEFAULT),
              loc, ("cannot copy " + source_path + ":" + src_loc.path).c_str());
  try {
    Handle g = h5::OpenGroup(impl_->data.get(), partial, impl_->DataLoc());
    h5::WriteBoolAttr(g.get(), "annotated", annotated, loc);
  } catch (...) {
    H5Ldelete(impl_->data.get(), partial.c_str(), H5P_DEFAULT);
    throw;
  }
  impl_->Publish(index, frames);
  return index;
}

void DatasetWriter::SetDataAttr(const std::string& name, int64_t value) {
  if (!impl_->file.valid()) throw std::logic_error("DatasetWriter::SetDataAttr: writer is closed");
  h5::WriteInt64Attr(impl_->data.get(), name, value, impl_->DataLoc());
  CheckStatus(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), {impl_->path, "/"}, "cannot flush");
}

void DatasetWriter::AbortDemo() {
  if (!impl_->demo) return;
  impl_->DeleteOpenDemo();
}

void DatasetWriter::Close() {
  if (!impl_->file.valid()) return;
  impl_->DeleteOpenDemo();
  impl_->WriteDataAttrs();
  impl_->data.Reset();
  // The id is gone whether or not the close succeeds; don't close it twice.
  const herr_t s = H5Fclose(impl_->file.release());
  CheckStatus(s, {impl_->path, "/"}, "cannot close file");
}

int DatasetWriter::num_demos() const { return impl_->num_demos; }
bool DatasetWriter::demo_open() const { return impl_->demo != nullptr; }
int DatasetWriter::frames_in_open_demo() const { return impl_->demo ? impl_->demo->frames : 0; }
const std::string& DatasetWriter::path() const { return impl_->path; }

}  // namespace tts::dataset
