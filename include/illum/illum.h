#pragma once

// The one include for programs that use illum as a library.

#include "illum/io/breakdown_json.h"
#include "illum/io/image_io.h"
#include "illum/io/probe_yaml.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/image.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"
#include "illum/scene/scene_description.h"
#include "illum/shading/depth_cue.h"
#include "illum/shading/optics.h"
#include "illum/shading/probe.h"
#include "illum/shading/terms.h"
#include "illum/shading/validate.h"
#include "illum/util/error.h"
#include "illum/version.h"
