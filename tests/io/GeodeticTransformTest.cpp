#include "stp/io/GeodeticTransform.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ExportFixtures.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp {
namespace {

// swisstopo, "Approximate formulas for the transformation between Swiss projection coordinates
// and WGS84" (accuracy about 0.1"): LV03 (600000, 200000), the old Bern observatory, is
// 46.9510811 N 7.4386372 E; their worked example (700000, 100000) is 46 02' 38.87" N,
// 8 43' 49.79" E. The approximations agree with the rigorous transformation to about 1 m.
constexpr double kBernLatitude = 46.9510811;
constexpr double kBernLongitude = 7.4386372;
constexpr double kExampleLatitude = 46.0 + 2.0 / 60.0 + 38.87 / 3600.0;
constexpr double kExampleLongitude = 8.0 + 43.0 / 60.0 + 49.79 / 3600.0;
constexpr double kFormulaTolerance = 1e-5;  // [deg]: about 1.1 m north, 0.8 m east

TEST(GeodeticTransform, Lv03OriginMatchesItsPublishedWgs84Position) {
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem);
  const GeodeticPoint bern = transform.toWgs84(600000.0, 200000.0, 540.0);
  EXPECT_NEAR(bern.latitude, kBernLatitude, kFormulaTolerance);
  EXPECT_NEAR(bern.longitude, kBernLongitude, kFormulaTolerance);
  EXPECT_EQ(bern.height, 540.0);  // kDem: the DEM's own heights
  const GeodeticPoint example = transform.toWgs84(700000.0, 100000.0, 600.0);
  EXPECT_NEAR(example.latitude, kExampleLatitude, kFormulaTolerance);
  EXPECT_NEAR(example.longitude, kExampleLongitude, kFormulaTolerance);
  EXPECT_EQ(transform.demCrsName(), "CH1903 / LV03");
  EXPECT_NE(transform.heightLabel().find("not declared"), std::string::npos);
}

TEST(GeodeticTransform, Lv95AndLv03OriginsAreTheSamePlace) {
  const GeodeticTransform lv03(test::lv03Geometry(), HeightReference::kDem);
  const GeodeticTransform lv95(
      GridGeometry(2590000.0, 1210000.0, 10.0, 2000, 2000, crsWktFromDefinition("EPSG:2056")),
      HeightReference::kDem);
  const GeodeticPoint a = lv03.toWgs84(600000.0, 200000.0, 0.0);
  const GeodeticPoint b = lv95.toWgs84(2600000.0, 1200000.0, 0.0);
  EXPECT_NEAR(a.latitude, b.latitude, 2e-6);
  EXPECT_NEAR(a.longitude, b.longitude, 2e-6);
}

TEST(GeodeticTransform, HeightConversionFromAnUndeclaredDatumIsRefused) {
  EXPECT_THROW(GeodeticTransform(test::lv03Geometry(), HeightReference::kEllipsoid), GeoreferenceError);
  EXPECT_THROW(GeodeticTransform(test::lv03Geometry(), HeightReference::kEgm96), GeoreferenceError);
}

TEST(GeodeticTransform, AHorizontalCrsIsNotAVerticalDatumAndAGridNeedsACrs) {
  EXPECT_THROW(GeodeticTransform(test::lv03Geometry(), HeightReference::kEllipsoid, "EPSG:4326"),
               GeoreferenceError);
  EXPECT_THROW(GeodeticTransform(test::lv03Geometry(), HeightReference::kEllipsoid, "no such thing"),
               GeoreferenceError);
  EXPECT_THROW(GeodeticTransform(GridGeometry(0.0, 0.0, 1.0, 10, 10), HeightReference::kDem),
               GeoreferenceError);
}

TEST(GeodeticTransform, Egm96HeightsBecomeEllipsoidalByTheGeoidUndulation) {
  const auto undulation = GeodeticTransform::egm96Undulation(kBernLongitude, kBernLatitude);
  if (!undulation) GTEST_SKIP() << "PROJ's EGM96 grid (egm96_15.gtx / us_nga_egm96_15.tif) is not installed";
  // EGM96 N in western Europe is 45-52 m; at Bern about 49 m.
  EXPECT_GT(*undulation, 45.0);
  EXPECT_LT(*undulation, 52.0);
  const GeodeticTransform toEllipsoid(test::lv03Geometry(), HeightReference::kEllipsoid, "EPSG:5773");
  const GeodeticPoint p = toEllipsoid.toWgs84(600000.0, 200000.0, 540.0);
  const auto here = GeodeticTransform::egm96Undulation(p.longitude, p.latitude);
  ASSERT_TRUE(here);
  EXPECT_NEAR(p.height - 540.0, *here, 1e-3);
  // DEM already in EGM96 and EGM96 requested: unchanged.
  const GeodeticTransform same(test::lv03Geometry(), HeightReference::kEgm96, "EPSG:5773");
  EXPECT_NEAR(same.toWgs84(600000.0, 200000.0, 540.0).height, 540.0, 1e-6);
  EXPECT_EQ(same.heightLabel(), "EGM96 height (EPSG:5773)");
}

TEST(GeodeticTransform, Ln02HeightsAreConvertedProperlyOrRefusedNeverPassedThrough) {
  // LN02 to the ellipsoid needs swisstopo's CHGeo2004 grid; PROJ's only other route is a ballpark
  // no-op, which would put the aircraft about 48 m lower than labelled.
  try {
    const GeodeticTransform t(test::lv03Geometry(), HeightReference::kEllipsoid, "EPSG:5728");
    const double offset = t.toWgs84(600000.0, 200000.0, 540.0).height - 540.0;
    EXPECT_GT(offset, 45.0);
    EXPECT_LT(offset, 52.0);
  } catch (const GeoreferenceError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("LN02"), std::string::npos) << message;
    EXPECT_NE(message.find("projinfo"), std::string::npos) << message;
  }
}

TEST(GeodeticTransform, NamesItsHeightReferences) {
  EXPECT_STREQ(toString(HeightReference::kDem), "dem");
  EXPECT_STREQ(toString(HeightReference::kEgm96), "egm96");
  EXPECT_STREQ(toString(HeightReference::kEllipsoid), "ellipsoid");
  const GeodeticTransform declared(test::lv03Geometry(), HeightReference::kDem, "EPSG:5728");
  EXPECT_EQ(declared.demVerticalDatum(), "LN02 height (EPSG:5728)");
  EXPECT_EQ(declared.heightLabel(), "DEM heights, LN02 height (EPSG:5728)");
}

TEST(GeodeticTransform, ReadsTheVerticalDatumOfACompoundCrs) {
  const GridGeometry compound(590000.0, 210000.0, 10.0, 2000, 2000, crsWktFromDefinition("EPSG:21781+5728"));
  const GeodeticTransform t(compound, HeightReference::kDem);
  EXPECT_EQ(t.demCrsName(), "CH1903 / LV03");
  EXPECT_NE(t.demVerticalDatum().find("LN02"), std::string::npos) << t.demVerticalDatum();
  const GeodeticPoint p = t.toWgs84(600000.0, 200000.0, 540.0);
  EXPECT_NEAR(p.latitude, kBernLatitude, kFormulaTolerance);
  EXPECT_EQ(p.height, 540.0);
  // The conversion is as strict as with a named datum.
  try {
    const GeodeticTransform e(compound, HeightReference::kEllipsoid);
    EXPECT_NEAR(e.toWgs84(600000.0, 200000.0, 540.0).height - 540.0, 49.5, 2.5);
  } catch (const GeoreferenceError& e) {
    EXPECT_NE(std::string(e.what()).find("ballpark"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stp
