#pragma once
/// \file BeamCrossSection.hpp
/// \brief The cross-section of the micropolar beam: area and second moment about the z axis.

#include <string>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::micropolar {

/// \brief A doubly symmetric cross-section whose centroid lies on the beam axis x2 = x3 = 0.
///
/// Scene sublist "Cross Section": Shape = "Circular" with Radius R (A = pi R^2, I = pi R^4 / 4)
/// or Shape = "Rectangular" with Width b (along x3) and Height h (along x2, the bending direction):
/// A = b h, I = b h^3 / 12. The first moment S = int x2 dA vanishes for both, which removes the
/// u-theta coupling blocks of eq. (20) (docs/theory/micropolar-beam.md). A missing or
/// non-positive size is an InputError naming the parameter.
class BeamCrossSection {
 public:
  enum class Shape { Circular, Rectangular };

  /// Circular section of radius \p radius.
  static BeamCrossSection circular(double radius);
  /// Rectangular section, \p width along x3, \p height along x2.
  static BeamCrossSection rectangular(double width, double height);
  /// Builds the section from a validated "Cross Section" list.
  explicit BeamCrossSection(const Teuchos::ParameterList& sectionList);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  Shape shape() const { return shape_; }
  /// A = int dA
  double area() const { return area_; }
  /// I = int x2^2 dA
  double secondMoment() const { return inertia_; }
  /// S = int x2 dA (0: the axis is the centroidal axis)
  double firstMoment() const { return 0.0; }
  /// Extent along x2 (2R or h), for slenderness L / depth.
  double depth() const { return depth_; }

 private:
  BeamCrossSection(Shape s, double area, double inertia, double depth)
      : shape_(s), area_(area), inertia_(inertia), depth_(depth) {}
  Shape shape_ = Shape::Rectangular;
  double area_ = 0.0, inertia_ = 0.0, depth_ = 0.0;
};

}  // namespace grainbridge::micropolar
