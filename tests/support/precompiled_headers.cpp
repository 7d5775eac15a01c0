// The translation unit that compiles the tests' shared precompiled headers (tests/CMakeLists.txt).
