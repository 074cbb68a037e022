// The gtest binaries' precompiled headers: the project's common set and GoogleTest
// (see orchard_pch.hpp).
#pragma once
#include "orchard_pch.hpp"
#include <gtest/gtest.h>
