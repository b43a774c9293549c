#include "harness/dataset/dataset_reader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "harness/dataset/h5_heap.h"
#include "harness/dataset/h5_util.h"

namespace tts::dataset {

using h5::Check;
using h5::CheckStatus;
using h5::Handle;
using h5::Loc;

namespace {

// Expected element type of a dataset, checked by class, sign and size.
struct Elem {
  H5T_class_t cls;
  H5T_sign_t sign;  // H5T_SGN_ERROR for floats
  size_t size;
  hid_t mem;
  const char* name;
};
const Elem kU8{H5T_INTEGER, H5T_SGN_NONE, 1, H5T_NATIVE_UINT8, "uint8"};
const Elem kU16{H5T_INTEGER, H5T_SGN_NONE, 2, H5T_NATIVE_UINT16, "uint16"};
const Elem kI32{H5T_INTEGER, H5T_SGN_2, 4, H5T_NATIVE_INT32, "int32"};
const Elem kF32{H5T_FLOAT, H5T_SGN_ERROR, 4, H5T_NATIVE_FLOAT, "float32"};
const Elem kF64{H5T_FLOAT, H5T_SGN_ERROR, 8, H5T_NATIVE_DOUBLE, "float64"};

std::string Shape(const std::vector<hsize_t>& d) {
  std::string s = "(";
  for (size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
  return s + ")";
}

// An opened, checked dataset of shape (T, frame_dims...), read one frame at a time.
struct FrameSource {
  Handle ds;
  Loc loc;
  const Elem* elem = nullptr;
  std::vector<hsize_t> frame_dims;
  size_t frame_values = 1;

  void Open(hid_t parent, const std::string& name, const Loc& parent_loc, const Elem& e, hsize_t T,
            std::vector<hsize_t> fdims) {
    ds = h5::OpenDataset(parent, name, parent_loc);
    loc = {parent_loc.file, parent_loc.path + "/" + name};
    elem = &e;
    frame_dims = std::move(fdims);
    Handle type = Check(H5Dget_type(ds.get()), H5Tclose, loc, "cannot get type");
    const H5T_class_t cls = H5Tget_class(type.get());
    const bool sign_ok = cls != H5T_INTEGER || H5Tget_sign(type.get()) == e.sign;
    if (cls != e.cls || !sign_ok || H5Tget_size(type.get()) != e.size)
      h5::Fail(loc.file, loc.path, std::string("wrong type: expected ") + e.name);
    Handle space = Check(H5Dget_space(ds.get()), H5Sclose, loc, "cannot get dataspace");
    std::vector<hsize_t> want{T};
    want.insert(want.end(), frame_dims.begin(), frame_dims.end());
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> got(rank > 0 ? static_cast<size_t>(rank) : 0);
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), got.data(), nullptr);
    if (got != want) h5::Fail(loc.file, loc.path, "wrong shape: expected " + Shape(want) + ", got " + Shape(got));
    for (hsize_t d : frame_dims) frame_values *= d;
  }

  void Read(hsize_t t, void* out) const {
    std::vector<hsize_t> start{t}, count{1};
    for (hsize_t d : frame_dims) {
      start.push_back(0);
      count.push_back(d);
    }
    Handle fspace = Check(H5Dget_space(ds.get()), H5Sclose, loc, "cannot get dataspace");
    CheckStatus(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), loc,
                "cannot select frame");
    Handle mspace = Check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, loc,
                          "cannot create memory space");
    if (H5Dread(ds.get(), elem->mem, mspace.get(), fspace.get(), H5P_DEFAULT, out) < 0)
      h5::Fail(loc.file, loc.path, "cannot read frame " + std::to_string(t));
  }
};

// A demo holds a handful of relation changes; the bound keeps a corrupt extent from allocating.
constexpr hssize_t kMaxTransitions = 1 << 16;

std::vector<Transition> ReadTransitions(hid_t group, const Loc& demo_loc, int num_samples) {
  Handle ds = h5::OpenDataset(group, "transitions", demo_loc);
  const Loc loc{demo_loc.file, demo_loc.path + "/transitions"};
  Handle ftype = Check(H5Dget_type(ds.get()), H5Tclose, loc, "cannot get type");
  if (H5Tget_class(ftype.get()) != H5T_COMPOUND) h5::Fail(loc.file, loc.path, "expected a compound");
  const char* fields[] = {"frame_start", "frame_end", "subject", "relation_from", "relation_to", "object"};
  for (const char* f : fields) {
    if (H5Tget_member_index(ftype.get(), f) < 0) {
      H5Eclear2(H5E_DEFAULT);
      h5::Fail(loc.file, loc.path, std::string("missing field ") + f);
    }
  }
  // The strings as stored (heap IDs), resolved by h5_heap.h rather than by libhdf5.
  struct Row {
    int32_t frame_start, frame_end;
    h5::RawVlen names[4];  // subject, relation_from, relation_to, object
  };
  Handle str = h5::RawVlenType();
  Handle mem(H5Tcreate(H5T_COMPOUND, sizeof(Row)), H5Tclose);
  H5Tinsert(mem.get(), "frame_start", HOFFSET(Row, frame_start), H5T_NATIVE_INT32);
  H5Tinsert(mem.get(), "frame_end", HOFFSET(Row, frame_end), H5T_NATIVE_INT32);
  for (int f = 0; f < 4; ++f)
    H5Tinsert(mem.get(), fields[2 + f], HOFFSET(Row, names) + f * sizeof(h5::RawVlen), str.get());
  Handle space = Check(H5Dget_space(ds.get()), H5Sclose, loc, "cannot get dataspace");
  if (H5Sget_simple_extent_ndims(space.get()) != 1) h5::Fail(loc.file, loc.path, "expected rank 1");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<Transition> out;
  if (n <= 0) return out;
  if (n > kMaxTransitions)
    h5::Fail(loc.file, loc.path, std::to_string(n) + " transitions, more than the " + std::to_string(kMaxTransitions) +
                                     " a demo may have");
  std::vector<Row> rows(static_cast<size_t>(n));
  CheckStatus(H5Dread(ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()), loc, "cannot read dataset");
  std::vector<h5::RawVlen> ids;
  for (const Row& r : rows) ids.insert(ids.end(), std::begin(r.names), std::end(r.names));
  const std::vector<std::string> names = h5::ResolveVlenStrings(ds.get(), ids, loc);
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string* s = &names[4 * i];
    out.push_back({rows[i].frame_start, rows[i].frame_end, s[0], s[1], s[2], s[3]});
  }
  for (const auto& t : out) {
    if (t.frame_start < 0 || t.frame_end < t.frame_start || t.frame_end >= num_samples)
      h5::Fail(loc.file, loc.path, "transition frames outside the demo");
  }
  return out;
}

}  // namespace

struct DatasetReader::Impl {
  std::string path;
  Handle file;
  int format_version = 0;
  std::string env_args;
  std::vector<DemoInfo> demos;

  // Opened, checked datasets of one demo.
  struct Sources {
    Handle group;
    FrameSource tp_rgb, eih_rgb, tp_depth, eih_depth, tp_seg, eih_seg, tp_cam, eih_cam;
    FrameSource joint_pos, joint_vel, tcp_pose, gripper_width, actions, object_poses, relations;
    bool has_actions = false;
  };
  std::map<std::string, Sources> sources;

  DemoInfo LoadDemo(hid_t data, const std::string& name, int index) {
    const Loc loc{path, "/data/" + name};
    Sources src;
    src.group = h5::OpenGroup(data, name, {path, "/data"});
    const hid_t g = src.group.get();
    DemoInfo info;
    info.name = name;
    info.index = index;
    DemoSpec& spec = info.spec;
    spec.scenario = h5::ReadStringAttr(g, "scenario", loc);
    spec.seed = h5::ReadUint64Attr(g, "seed", loc);
    try {
      spec.embodiment = EmbodimentFromString(h5::ReadStringAttr(g, "embodiment", loc));
    } catch (const std::invalid_argument& e) {
      h5::Fail(path, loc.path + "@embodiment", e.what());
    }
    spec.annotated = h5::ReadBoolAttr(g, "annotated", loc);
    const int64_t T = h5::ReadInt64Attr(g, "num_samples", loc);
    if (T < 0) h5::Fail(path, loc.path + "@num_samples", "negative");
    info.num_samples = static_cast<int>(T);

    // The image size comes from the third-person RGB; every other dataset must agree.
    const Loc obs_loc{path, loc.path + "/obs"};
    Handle obs = h5::OpenGroup(g, "obs", loc);
    {
      Handle rgb = h5::OpenDataset(obs.get(), "third_person_rgb", obs_loc);
      Handle space =
          Check(H5Dget_space(rgb.get()), H5Sclose, {path, obs_loc.path + "/third_person_rgb"}, "cannot get dataspace");
      hsize_t d[4] = {0, 0, 0, 0};
      if (H5Sget_simple_extent_ndims(space.get()) != 4)
        h5::Fail(path, obs_loc.path + "/third_person_rgb", "wrong rank: expected 4 (T, H, W, 3)");
      H5Sget_simple_extent_dims(space.get(), d, nullptr);
      spec.height = static_cast<int>(d[1]);
      spec.width = static_cast<int>(d[2]);
    }
    const hsize_t H = spec.height, W = spec.width;
    const hid_t o = obs.get();
    src.tp_rgb.Open(o, "third_person_rgb", obs_loc, kU8, T, {H, W, 3});
    src.eih_rgb.Open(o, "eye_in_hand_rgb", obs_loc, kU8, T, {H, W, 3});
    src.tp_depth.Open(o, "third_person_depth", obs_loc, kF32, T, {H, W});
    src.eih_depth.Open(o, "eye_in_hand_depth", obs_loc, kF32, T, {H, W});
    src.tp_seg.Open(o, "third_person_seg", obs_loc, kU16, T, {H, W});
    src.eih_seg.Open(o, "eye_in_hand_seg", obs_loc, kU16, T, {H, W});
    src.tp_cam.Open(o, "third_person_camera_pose", obs_loc, kF64, T, {7});
    src.eih_cam.Open(o, "eye_in_hand_camera_pose", obs_loc, kF64, T, {7});
    auto intrinsics = [&](const FrameSource& rgb) {
      const std::vector<double> k = h5::ReadDoubleArrayAttr(rgb.ds.get(), "intrinsics", 4, rgb.loc);
      return robots::Intrinsics{spec.width, spec.height, k[0], k[1], k[2], k[3]};
    };
    spec.third_person_K = intrinsics(src.tp_rgb);
    spec.eye_in_hand_K = intrinsics(src.eih_rgb);
    src.joint_pos.Open(o, "joint_pos", obs_loc, kF64, T, {7});
    src.joint_vel.Open(o, "joint_vel", obs_loc, kF64, T, {7});
    src.tcp_pose.Open(o, "tcp_pose", obs_loc, kF64, T, {7});
    src.gripper_width.Open(o, "gripper_width", obs_loc, kF64, T, {});
    src.has_actions = spec.embodiment == Embodiment::kRobot;
    if (src.has_actions) src.actions.Open(g, "actions", loc, kF64, T, {8});

    const Loc states_loc{path, loc.path + "/states"};
    Handle states = h5::OpenGroup(g, "states", loc);
    {
      Handle op = h5::OpenDataset(states.get(), "object_poses", states_loc);
      spec.object_names = h5::ReadStringArrayAttr(op.get(), "object_names", {path, states_loc.path + "/object_poses"});
    }
    src.object_poses.Open(states.get(), "object_poses", states_loc, kF64, T, {spec.object_names.size(), 7});
    {
      Handle rel = h5::OpenDataset(g, "relations", loc);
      const Loc rel_loc{path, loc.path + "/relations"};
      std::vector<hsize_t> dims;
      const auto flat = h5::ReadStringArrayAttr(rel.get(), "pairs", rel_loc, &dims);
      if (dims.size() != 2 || dims[1] != 2) h5::Fail(path, rel_loc.path + "@pairs", "wrong shape: expected (P, 2)");
      for (size_t i = 0; i + 1 < flat.size(); i += 2) spec.relation_pairs.push_back({flat[i], flat[i + 1]});
      spec.relation_vocabulary = h5::ReadStringArrayAttr(rel.get(), "vocabulary", rel_loc);
      const auto names = h5::ReadStringArrayAttr(rel.get(), "instances", rel_loc);
      const auto ids = h5::ReadInt64ArrayAttr(rel.get(), "instance_seg_ids", names.size(), rel_loc);
      for (size_t i = 0; i < names.size(); ++i) {
        if (ids[i] < 0 || ids[i] > 0xffff) h5::Fail(path, rel_loc.path + "@instance_seg_ids", "id outside uint16");
        spec.instances.push_back({names[i], static_cast<uint16_t>(ids[i])});
      }
    }
    src.relations.Open(g, "relations", loc, kI32, T, {spec.relation_pairs.size()});
    info.transitions = ReadTransitions(g, loc, info.num_samples);
    sources.emplace(name, std::move(src));
    return info;
  }
};

DatasetReader::DatasetReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  h5::SilenceHdf5Errors();
  impl_->path = path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) h5::Fail(path, "/", "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) h5::Fail(path, "/", "not an HDF5 file");
  impl_->file = h5::OpenForReading(path);
  Handle data = h5::OpenGroup(impl_->file.get(), "data", {path, ""});
  const Loc dloc{path, "/data"};
  impl_->format_version = static_cast<int>(h5::ReadInt64Attr(data.get(), "format_version", dloc));
  if (impl_->format_version != kFormatVersion)
    h5::Fail(path, "/data@format_version",
             "unsupported format version " + std::to_string(impl_->format_version) +
                 " (reader: " + std::to_string(kFormatVersion) + ")");
  impl_->env_args = h5::ReadStringAttr(data.get(), "env_args", dloc);
  // demo_K only: a demo_K.partial is a demo whose writing never finished.
  std::vector<std::pair<int, std::string>> listed;
  for (const auto& n : h5::ListLinks(data.get(), dloc)) {
    bool partial = false;
    const int k = h5::ParseDemoName(n, &partial);
    if (k >= 0 && !partial) listed.emplace_back(k, n);
  }
  std::sort(listed.begin(), listed.end());
  for (const auto& [k, n] : listed) impl_->demos.push_back(impl_->LoadDemo(data.get(), n, k));
}

DatasetReader::~DatasetReader() = default;
DatasetReader::DatasetReader(DatasetReader&&) noexcept = default;
DatasetReader& DatasetReader::operator=(DatasetReader&&) noexcept = default;

const std::string& DatasetReader::path() const { return impl_->path; }
int DatasetReader::format_version() const { return impl_->format_version; }
const std::string& DatasetReader::env_args_json() const { return impl_->env_args; }
const std::vector<DemoInfo>& DatasetReader::demos() const { return impl_->demos; }

const DemoInfo& DatasetReader::demo(const std::string& name) const {
  for (const auto& d : impl_->demos)
    if (d.name == name) return d;
  h5::Fail(impl_->path, "/data/" + name, "no such demo");
}

Sample DatasetReader::ReadSample(const DemoInfo& demo, int t) const {
  Sample s;
  ReadSample(demo, t, &s);
  return s;
}

void DatasetReader::ReadSample(const DemoInfo& demo, int t, Sample* out) const {
  auto it = impl_->sources.find(demo.name);
  if (it == impl_->sources.end()) h5::Fail(impl_->path, "/data/" + demo.name, "no such demo");
  if (t < 0 || t >= demo.num_samples)
    throw std::out_of_range(impl_->path + ": /data/" + demo.name + ": frame " + std::to_string(t) + " outside [0, " +
                            std::to_string(demo.num_samples) + ")");
  const Impl::Sources& src = it->second;
  const int W = demo.spec.width, H = demo.spec.height;
  const hsize_t ht = static_cast<hsize_t>(t);
  Sample& s = *out;
  for (auto* v : {&s.third_person, &s.eye_in_hand}) {
    v->rgb = robots::RgbImage(W, H);
    v->depth_m = robots::DepthImage(W, H);
    v->segmentation = robots::SegmentationImage(W, H);
  }
  src.tp_rgb.Read(ht, s.third_person.rgb.data.data());
  src.eih_rgb.Read(ht, s.eye_in_hand.rgb.data.data());
  src.tp_depth.Read(ht, s.third_person.depth_m.data.data());
  src.eih_depth.Read(ht, s.eye_in_hand.depth_m.data.data());
  src.tp_seg.Read(ht, s.third_person.segmentation.data.data());
  src.eih_seg.Read(ht, s.eye_in_hand.segmentation.data.data());
  double cam[7];
  src.tp_cam.Read(ht, cam);
  s.third_person.world_T_cam = PoseFromVector(cam);
  src.eih_cam.Read(ht, cam);
  s.eye_in_hand.world_T_cam = PoseFromVector(cam);
  src.joint_pos.Read(ht, s.joint_pos_rad.data());
  src.joint_vel.Read(ht, s.joint_vel_radps.data());
  double v7[7];
  src.tcp_pose.Read(ht, v7);
  s.base_T_tcp = PoseFromVector(v7);
  src.gripper_width.Read(ht, &s.gripper_width_m);
  if (src.has_actions) {
    double a[8];
    src.actions.Read(ht, a);
    s.action = Action{PoseFromVector(a), a[7]};
  } else {
    s.action.reset();
  }
  const size_t n = demo.spec.object_names.size();
  std::vector<double> poses(n * 7);
  src.object_poses.Read(ht, poses.data());
  s.world_T_objects.resize(n);
  for (size_t i = 0; i < n; ++i) s.world_T_objects[i] = PoseFromVector(poses.data() + 7 * i);
  std::vector<int32_t> rel(demo.spec.relation_pairs.size());
  src.relations.Read(ht, rel.data());
  s.relations.assign(rel.begin(), rel.end());
}

std::optional<int64_t> DatasetReader::DataAttr(const std::string& name) const {
  Handle data = h5::OpenGroup(impl_->file.get(), "data", {impl_->path, ""});
  if (!h5::AttrExists(data.get(), name)) return std::nullopt;
  return h5::ReadInt64Attr(data.get(), name, {impl_->path, "/data"});
}

namespace {

ViewTracks ReadViewTracks(hid_t segment, const std::string& view, int frames, const Loc& seg_loc) {
  const Loc loc{seg_loc.file, seg_loc.path + "/" + view};
  Handle g = h5::OpenGroup(segment, view, seg_loc);
  ViewTracks v;
  v.frames = frames;
  {
    Handle ds = h5::OpenDataset(g.get(), "instance", loc);
    Handle space = Check(H5Dget_space(ds.get()), H5Sclose, {loc.file, loc.path + "/instance"}, "cannot get dataspace");
    if (H5Sget_simple_extent_ndims(space.get()) != 1)
      h5::Fail(loc.file, loc.path + "/instance", "wrong rank: expected 1 (Q)");
    v.points = static_cast<int>(H5Sget_simple_extent_npoints(space.get()));
  }
  const hsize_t L = frames, Q = v.points;
  v.instance.resize(Q);
  v.gt_uv.resize(L * Q * 2);
  v.lk_uv.resize(L * Q * 2);
  v.gt_visible.resize(L * Q);
  v.lk_tracked.resize(L * Q);
  Handle b = h5::BoolType();
  h5::ReadArray(g.get(), "instance", H5T_STD_I8LE, H5T_NATIVE_INT8, {Q}, v.instance.data(), loc);
  h5::ReadArray(g.get(), "gt_uv", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {L, Q, 2}, v.gt_uv.data(), loc);
  h5::ReadArray(g.get(), "gt_visible", b.get(), b.get(), {L, Q}, v.gt_visible.data(), loc);
  h5::ReadArray(g.get(), "lk_uv", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {L, Q, 2}, v.lk_uv.data(), loc);
  h5::ReadArray(g.get(), "lk_tracked", b.get(), b.get(), {L, Q}, v.lk_tracked.data(), loc);
  return v;
}

}  // namespace

std::vector<SegmentTracks> DatasetReader::ReadTracks(const DemoInfo& demo) const {
  auto it = impl_->sources.find(demo.name);
  if (it == impl_->sources.end()) h5::Fail(impl_->path, "/data/" + demo.name, "no such demo");
  const Loc demo_loc{impl_->path, "/data/" + demo.name};
  Handle tracks = h5::OpenGroup(it->second.group.get(), "tracks", demo_loc);
  const Loc loc{impl_->path, demo_loc.path + "/tracks"};
  std::vector<SegmentTracks> out;
  for (size_t m = 0; m < demo.transitions.size(); ++m) {
    const std::string name = "segment_" + std::to_string(m);
    if (!h5::LinkExists(tracks.get(), name)) continue;
    const Loc seg_loc{loc.file, loc.path + "/" + name};
    Handle seg = h5::OpenGroup(tracks.get(), name, loc);
    const Transition& t = demo.transitions[m];
    const int L = t.frame_end - t.frame_start + 1;
    SegmentTracks st;
    st.transition = static_cast<int>(m);
    st.third_person = ReadViewTracks(seg.get(), "third_person", L, seg_loc);
    st.eye_in_hand = ReadViewTracks(seg.get(), "eye_in_hand", L, seg_loc);
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace tts::dataset
