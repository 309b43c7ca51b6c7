// The one source of server_test_pch (tests/CMakeLists.txt): the target exists to compile the
// precompiled header that concurrency_tests, service_unit_tests and slow_tests reuse.
