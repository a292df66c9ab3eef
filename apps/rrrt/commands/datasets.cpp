// rrrt datasets: list and generate the paper's procedural benchmark scenes.
#include "datasets/scene_generator.h"
#include "geometry/input_error.h"
#include "rrrt/command.h"

#include <cstdio>
#include <iostream>
#include <string>

namespace rrrt::app {
namespace {

std::string g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

int list(const Args& args) {
  for (const char* option : {"--scale", "--clearance", "--out"})
    if (args.has(option))
      throw InputError(std::string("rrrt datasets list: option ") + option + " applies to 'generate' only");
  if (args.positional().size() > 1)
    throw InputError("rrrt datasets list: unexpected argument '" + args.positional()[1] + "'");
  for (const auto& gen : datasets::scene_generators()) {
    const datasets::GeneratedScene scene = gen.generate();
    std::cout << gen.name << ": " << gen.summary << "\n";
    if (gen.parameters.empty()) std::cout << "  parameters: none\n";
    for (const auto& p : gen.parameters)
      std::cout << "  --" << p.name << " " << g(p.min_value) << " to " << g(p.max_value) << ", default "
                << g(p.default_value) << " (" << p.unit << "): " << p.help << "\n";
    std::cout << "  triangles: robot " << scene.robot.num_triangles() << " (paper " << gen.paper.robot_triangles
              << "), obstacles " << scene.obstacle_triangles() << " in " << scene.obstacles.size() << " (paper "
              << gen.paper.obstacle_triangles << " in " << gen.paper.obstacle_count << ")\n";
    for (const auto& passage : scene.passages)
      std::cout << "  narrow passage: " << passage.description << ", clearance " << g(passage.clearance) << "\n";
  }
  return 0;
}

int generate(const Args& args) {
  const auto& pos = args.positional();
  if (pos.size() < 2) throw InputError("rrrt datasets generate: missing scene NAME (see 'rrrt datasets list')");
  if (pos.size() > 2) throw InputError("rrrt datasets generate: unexpected argument '" + pos[2] + "'");
  const datasets::SceneGenerator& gen = datasets::scene_generator(pos[1]);
  if (!args.has("--out")) throw InputError("generate: missing --out DIR");
  datasets::SceneParams params;
  for (const char* name : {"scale", "clearance"}) {
    const std::string option = std::string("--") + name;
    if (args.has(option)) params[name] = args.number(option, 0);
  }
  const datasets::GeneratedScene scene = gen.generate(params);  // validates the values
  const datasets::SceneFiles files = datasets::write_scene(scene, args.text("--out", ""));
  if (!args.has("--quiet")) {
    std::cout << "wrote " << files.problem << " (robot " << scene.robot.num_triangles() << " triangles, obstacles "
              << scene.obstacle_triangles() << "), " << files.robot << ", " << files.world << ", " << files.witness
              << " (" << scene.witness.size() << " waypoints)\n";
  }
  return 0;
}

int run(const Args& args) {
  const auto& pos = args.positional();
  if (pos.empty()) throw InputError("rrrt datasets: missing action (expected 'list' or 'generate NAME --out DIR')");
  if (pos[0] == "list") return list(args);
  if (pos[0] == "generate") return generate(args);
  throw InputError("rrrt datasets: unknown action '" + pos[0] + "' (expected list or generate)");
}

CommandRegistrar reg({"datasets",
                      "list or generate the paper's benchmark scenes (notch, torus, flange, alpha)",
                      "list | generate NAME [--scale S] [--clearance C] --out DIR",
                      {{"--scale", 1, "S", "notch only: robot scale, 0.80 to 0.95 (default 0.95)"},
                       {"--clearance", 1, "C", "torus, flange, alpha: passage clearance (see 'list' for ranges)"},
                       {"--out", 1, "DIR", "folder to write NAME.cfg, the meshes and NAME-witness.path into"},
                       quiet_option()},
                      run});

}  // namespace
}  // namespace rrrt::app
