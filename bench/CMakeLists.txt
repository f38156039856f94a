# Google Benchmark programs: build/bin/<library>_bench (see docs/performance.md).
aerie_add_benchmark(guidance DEPS aerie::guidance aerie::runtime)
aerie_add_benchmark(sim DEPS aerie::sim)
aerie_add_benchmark(control DEPS aerie::control)
aerie_add_benchmark(estimation DEPS aerie::estimation)
aerie_add_benchmark(runtime DEPS aerie::runtime)
aerie_add_benchmark(vision DEPS aerie::runtime aerie::vision)
aerie_add_benchmark(payload DEPS aerie::station aerie::payload aerie::sim)
aerie_add_benchmark(recording DEPS aerie::recording aerie::runtime)
