// placeholder, replaced by the fit benchmarks
