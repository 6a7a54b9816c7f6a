// `toponav run --config F [--duration-s N] [--out DIR] [--record] [--mission explore [--save-map
// M] | --map M (--goals G | --route-to X,Y,YAW) [--map-start X,Y,YAW]]`: the robot, on its
// devices. With no mission it holds the base still.
#include "exec/app/cli/command.h"
#include "exec/app/session/session.h"

namespace toponav::app::cli {

void AddRunCommand(CLI::App& app, Commands* commands) {
  auto o = std::make_shared<Configured<RunArgs>>();
  CLI::App* run = app.add_subcommand("run", "run the robot (devices from the config)");
  run->add_option("--config", o->config_path, "robot config YAML")->required();
  run->add_option("--duration-s", o->args.duration_s,
                  "stop after N seconds (default: until Ctrl-C)")
      ->check(Seconds(1e7));
  run->add_option("--out", o->args.out_dir, "output folder for summary.json, run.png, run.bag");
  run->add_flag("--record", o->args.record, "record a ROS 1 bag (DIR/run.bag)");
  run->add_option("--mission", o->args.mission, "explore: explore from nothing (no mission: hold)")
      ->check(CLI::IsMember({"explore"}));
  run->add_option("--save-map", o->args.save_map_path,
                  "with --mission explore: save the map here when the run ends");
  run->add_option("--map", o->args.map_path, "a saved map: localize on it and route over it");
  run->add_option("--goals", o->args.goals_path, "with --map: a goal list YAML (map frame)");
  AddPoseOption(run, "--route-to", "with --map: route to X,Y,YAW (map frame)", &o->args.route_to,
                &o->args.has_route_to);
  AddPoseOption(run, "--map-start",
                "with --map: where the robot stands in the map (without it the robot finds "
                "itself on the map by camera and laser, or says why it cannot)",
                &o->args.map_start, &o->args.has_map_start);
  AddRosOptions(run, &o->args, false);
  AddOutputOptions(run, &o->args.overwrite, &o->args.verbose, &o->args.record_if_space);
  commands->Add(run, RunConfigured(o, [](const RunArgs& a) {
                  return RunInOutputFolder(a.out_dir, a.overwrite,
                                           [&a] { return RunRobot(a).exit_code; });
                }));
}

}  // namespace toponav::app::cli
