// Mapping a parsed rai `.g` world to a Scene (rai_g.h has the rules; rai_scene_reader.h the reader,
// whose parts are in rai_frames.cpp, rai_agent.cpp, rai_bodies.cpp and rai_goals.cpp): frames and
// their attributes, world poses through the parent chain, roles, then the scene checked as every
// scene is.
#include <algorithm>

#include "core/limits.h"
#include "core/rai_scene_reader.h"

namespace regrasp {
namespace rai {
namespace {

std::string scene_name(const std::filesystem::path& file) {
  std::string name;
  for (char c : file.stem().string()) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    name += ok ? c : '_';
  }
  if (name.empty()) name = "scene";
  return name.substr(0, limits::kMaxNameLength);
}

}  // namespace

Scene RaiScene::build() {
  items_ = rai::read_g_file(file_);
  collect();
  for (Frame& f : frames_) read_attributes(f);
  lgp_dialect_ = std::any_of(frames_.begin(), frames_.end(), [](const Frame& f) {
    return f.roles.count("is_gripper") || f.roles.count("is_object") || f.roles.count("is_place") ||
           f.roles.count("is_pose");
  });
  read_terminal();
  for (std::size_t i = 0; i < frames_.size(); ++i) (void)world(static_cast<int>(i));
  find_owners();
  Scene s;
  s.file = file_;
  s.name = scene_name(file_);
  s.bounds = floor_bounds();
  read_agent(s);
  read_movables(s);
  read_goal(s);
  read_obstacles(s);
  detail::check_scene(s, source());
  return s;
}

}  // namespace rai

Scene load_rai_scene(const std::filesystem::path& file) { return rai::RaiScene(file).build(); }

}  // namespace regrasp
