// Headers precompiled once per kind of target (libraries, executables, gtest binaries) and
// force-included into every C++ unit of the project (CMake's target_precompile_headers with
// REUSE_FROM, set up in cmake/OrchardOptions.cmake). Only headers whose meaning does not
// depend on the project's own macros belong here: the standard library and Eigen. A unit that
// never includes them pays nothing but a larger symbol table; a PCH that does not match a
// unit's flags is ignored by the compiler, which then reads these headers as text.
#pragma once
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>
#if __has_include(<Eigen/Dense>)
#include <Eigen/Dense>
#endif
