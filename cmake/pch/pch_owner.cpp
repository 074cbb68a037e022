// The translation unit of a precompiled-header owner target (cmake/OrchardOptions.cmake): it
// exists so CMake has a target to build the shared PCH with; it defines nothing else.
namespace orchard::build {
int pch_owner_anchor() { return 0; }
}  // namespace orchard::build
