groove_add_benchmark(model_bench SOURCES model_bench.cpp DEPS groove::model)
