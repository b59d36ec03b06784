// ITK transform files (.tfm, .txt; "#Insight Transform File V1.0") as ITK and 3D Slicer write
// them, in LPS: AffineTransform / MatrixOffsetTransformBase, Euler3DTransform,
// VersorRigid3DTransform, TranslationTransform and IdentityTransform (double or float), with
// FixedParameters as the centre of rotation. And writing an AffineTransform_double_3_3.
//
// Direction: an ITK transform maps points of the FIXED image's space into the MOVING image's
// space (the direction resampling needs). The API names it so: movingFromFixed. Slicer saves
// a transform node's "to parent" transform inverted, so for a Slicer file
// movingFromFixed = childFromParent. To place the moving image in the fixed image's world use
// fixedFromMoving() = inverse(movingFromFixed).
#pragma once

#include "fusion/Math.h"
#include "io/output/OutputFile.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace phasecast::io {

struct ItkTransform {
    std::string type;       // e.g. "AffineTransform_double_3_3"
    dmat4 movingFromFixed{1.0};
    dmat4 fixedFromMoving() const { return glm::inverse(movingFromFixed); }
};

// Parses the text of a transform file; throws InputError naming the field.
ItkTransform parseItkTransform(std::string_view text, const std::filesystem::path& file);
ItkTransform readItkTransform(const std::filesystem::path& file);
// Refuses (InputError naming the file and "Parameters") a transform whose matrix is not a
// rotation: a mirror (negative determinant), a shear, or a scale (uniform scale is accepted
// when `allowUniformScale`, for a similarity). For a file that must hold a rigid start, such as
// register --init: taking its nearest rotation instead would register from a pose the file
// does not describe, and the result would be written as rigid.
void requireRigid(const ItkTransform& transform, const std::filesystem::path& file, bool allowUniformScale);

// Whether a file starts like an ITK transform file ("#Insight Transform File").
bool isItkTransformFile(const std::filesystem::path& file);

// Writes movingFromFixed as AffineTransform_double_3_3 (centre 0), atomically.
void writeItkTransform(const dmat4& movingFromFixed, const std::filesystem::path& file, Overwrite overwrite);

}  // namespace phasecast::io
