// An empty translation unit: the reference library is the whole archive of a model's
// explicit instantiations (tests/python/CMakeLists.txt), and a shared library needs a source.
