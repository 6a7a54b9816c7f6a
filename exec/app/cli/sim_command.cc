// `toponav sim [--config F] [--world W] [--scenario S] [--mission explore [--save-map M]] --out DIR
// [--duration-s N] [--record]`:
// the whole stack on the simulated robot, in virtual time.
#include "exec/app/cli/command.h"
#include "exec/app/session/session.h"

namespace toponav::app::cli {

void AddSimCommand(CLI::App& app, Commands* commands) {
  auto o = std::make_shared<Configured<SimArgs>>();
  CLI::App* sim = app.add_subcommand("sim", "run the whole stack on the simulated robot");
  sim->add_option("--config", o->config_path, "config YAML (default: built-in defaults)");
  sim->add_option("--world", o->args.world_path,
                  "world: map_server .yaml, Moving AI .map, BARN .world");
  sim->add_option("--scenario", o->args.scenario_path,
                  "scenario YAML (start, goals, obstacles, faults)");
  sim->add_option("--out", o->args.out_dir, "output folder for summary.json, run.png, run.bag");
  sim->add_option("--duration-s", o->args.duration_s, "simulated seconds (default: sim.duration_s)")
      ->check(Seconds(1e6));
  sim->add_option("--mission", o->args.mission,
                  "explore: explore from nothing and write the map (explored_map.json, map.png)")
      ->check(CLI::IsMember({"explore"}));
  sim->add_option("--save-map", o->args.save_map_path,
                  "with --mission explore: save the topological map here (periodically, and at "
                  "the end; docs/map_format.md)");
  sim->add_option("--labels", o->args.labels_path,
                  "room labels (labels.json): the simulated camera paints each room its own way");
  sim->add_option("--map", o->args.map_path,
                  "a saved map (--save-map): localize on it and route over it (without one "
                  "the goals are driven on odometry)");
  sim->add_option("--goals", o->args.goals_path,
                  "with --map: a goal list YAML (goals: [{x, y, yaw}, ...], map frame)");
  AddPoseOption(sim, "--route-to", "with --map: route to X,Y,YAW (map frame) through the map",
                &o->args.route_to, &o->args.has_route_to);
  AddPoseOption(sim, "--map-start",
                "with --map: the start pose X,Y,YAW in the map (without it the robot finds "
                "itself on the map: global start)",
                &o->args.map_start, &o->args.has_map_start);
  AddPoseOption(sim, "--start",
                "the simulated robot's start X,Y,YAW in the world (overrides the scenario's; "
                "with --map and no --map-start, the map is placed by its world origin)",
                &o->args.start, &o->args.has_start);
  sim->add_flag("--record", o->args.record, "record a ROS 1 bag (DIR/run.bag)");
  AddRosOptions(sim, &o->args, true);
  AddOutputOptions(sim, &o->args.overwrite, &o->args.verbose, &o->args.record_if_space);
  commands->Add(sim, RunConfigured(o, [](const SimArgs& a) {
                  return RunInOutputFolder(a.out_dir, a.overwrite,
                                           [&a] { return RunSim(a).exit_code; });
                }));
}

}  // namespace toponav::app::cli
