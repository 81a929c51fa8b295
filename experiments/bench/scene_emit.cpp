// Writing generated scene files with yaml-cpp's emitter (scene_emit.h).
#include "bench/scene_emit.h"

#include <cstdio>
#include <stdexcept>

namespace regrasp::bench::emit {

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

Seq nums(std::initializer_list<double> v, int decimals) {
  Seq s;
  for (double x : v) s.items.push_back(num(x, decimals));
  return s;
}

YAML::Emitter& operator<<(YAML::Emitter& e, const Seq& s) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const std::string& x : s.items) e << x;
  return e << YAML::EndSeq;
}

void box(YAML::Emitter& e, double sx, double sy, double sz) { box(e, sx, sy, num(sz)); }

void box(YAML::Emitter& e, double sx, double sy, const std::string& sz) {
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "box" << YAML::Value << Seq{{num(sx), num(sy), sz}}
    << YAML::EndMap;
}

void begin_scene(YAML::Emitter& e, const Head& h) {
  e.SetPreCommentIndent(3);
  std::string text = h.comment;
  if (!text.empty() && text.back() != '\n') text += '\n';
  text += h.more;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (!text.empty()) e << YAML::Comment(text);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << h.name;
  e << YAML::Key << "bounds" << YAML::Value << nums({h.bounds[0], h.bounds[1], h.bounds[2], h.bounds[3]});
  e << YAML::Key << "robot" << YAML::Value << h.robot;
  e << YAML::Key << "agent_start" << YAML::Value << nums({h.agent_start[0], h.agent_start[1]});
}

void wall(YAML::Emitter& e, double sx, double sy, const std::string& sz, double cx, double cy) {
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "shape" << YAML::Value;
  box(e, sx, sy, sz);
  e << YAML::Key << "pose" << YAML::Value << nums({cx, cy}) << YAML::EndMap;
}

std::string end_scene(YAML::Emitter& e) {
  e << YAML::EndMap;
  if (!e.good()) throw std::logic_error("scene writer: YAML emitter error: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

}  // namespace regrasp::bench::emit
