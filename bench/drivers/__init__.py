"""The benchmark drivers, one module a protocol; ``bench/run.py PROTOCOL ...`` runs one. Each
module has ``main(argv)``; what they share is ``common``."""

# protocol -> what it measures (bench/README.md says more, with the commands)
PROTOCOLS = {
    "costs": "what the core costs: instructions per ant step, an iteration, one case a map, threads, Python",
    "quality": "the thesis's cases and a spread of each Moving AI map's buckets, every planner",
    "large_maps": "every planner on every benchmark map, by issue 13's protocol, against A*",
    "param_study": "the parameter study behind the defaults, on the 20 x 20 maps",
    "mirror_check": "the thesis preset's shares at c* on three cases and their mirror images",
    "memory_by_map_size": "a run's peak memory against the map's size",
    "naive_speed": "an ant step against a plain pure-Python one",
    "soak_campaign": "a campaign on a failing Dask cluster",
    "anytime": "the best path so far against planner CPU, per map family, every planner, A*'s CPU beside",
    "query_setup": "what a query costs before it searches (move table, labels, A*'s memory), on 1,024² maps",
    "fuzz_loaders_report": "the runs of bench/fuzz_loaders.sh, from their logs",
    "corridor": "ACA with the corridor phase (colony, HPA*) on the 1,024² city maps, against A*",
    "ablation": "what does the work on large maps: every planner, one mechanism off at a time, restarts beside",
    "dynamic": "a robot on maps that change: every planner's session (reuse none, path, keep, local), D* Lite, A*",
}
