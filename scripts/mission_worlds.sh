# The worlds of the whole-mission benchmarks (sourced by bench_mission.sh and bench_loc_maps.sh,
# from the checkout's top): the tuning set first (the built-in world, where the mission was
# designed), then the report set (the Explore-Bench blueprints, never used for a choice).
fp=../shared/data/floorplans
mission_worlds=(config/worlds/two_rooms.yaml "$fp"/explore_bench/room_with_corner.yaml
                "$fp"/explore_bench/loop_with_corridor.yaml "$fp"/explore_bench/corridor.yaml
                "$fp"/explore_bench/loop.yaml)
