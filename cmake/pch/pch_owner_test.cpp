// The translation unit of the gtest binaries' precompiled-header owner
// (cmake/OrchardOptions.cmake): linked with gtest_main, it holds no test and is never run.
namespace orchard::build {
int pch_test_owner_anchor() { return 0; }
}  // namespace orchard::build
