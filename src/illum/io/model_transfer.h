// SPDX-License-Identifier: Apache-2.0
#pragma once

// A model read in one process and handed to another as bytes (an internal header of the io
// layer): the assimp reader runs assimp only in a child process that is thrown away
// (assimp_sandbox.cpp, importInChild), which sends back the ObjModel it made, or its error.
// What comes back is checked as untrusted input (a reader that corrupted the child's memory
// may send anything): sizes, indices, groups, textures and materials, before it is used.

#include <string>
#include <string_view>

#include "illum/io/obj_reader.h"
#include "illum/util/error.h"

namespace illum {

/// The model as bytes: its mesh, materials (their textures once each), warnings and the
/// file's own images.
std::string packModel(const ObjModel& model);
/// The error as bytes (its location and message).
std::string packError(const Error& error);

/// The model packModel packed, or throws the Error packError packed. Throws Error at `name`
/// ("the model's reader sent ...") for bytes that are neither, or a model that is not
/// consistent.
ObjModel unpackModel(std::string_view bytes, const std::string& name);

}  // namespace illum
