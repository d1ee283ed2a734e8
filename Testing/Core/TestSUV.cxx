// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// SUV arithmetic (dualvis/SUV.h, no VTK): DICOM times, body-weight SUV with decay to the series
// start or none for ADMIN, lean body mass and body surface area, CNTS and GML units, and a
// message naming the tag for every missing or wrong input.
#include "dualvis/SUV.h"

#include <gtest/gtest.h>

#include <cmath>

using dualvis::ComputeSUVFactor;
using dualvis::DICOMDateTimeToSeconds;
using dualvis::PETOverrides;
using dualvis::PETTags;
using dualvis::SUVNormalization;
using dualvis::SUVResult;

namespace
{
// STS_001's PET tags (../shared/data/README.md).
PETTags STSTags()
{
  PETTags t;
  t.Units = "BQML";
  t.DecayCorrection = "START ";
  t.CorrectedImage = "DECY\\ATTN\\SCAT\\DTIM\\RAN\\RADL\\DCAL\\SLSENS\\NORM ";
  t.PatientWeight = "71.0";
  t.PatientSize = "1.63";
  t.PatientSex = "M ";
  t.RadionuclideTotalDose = "3.88777472E8";
  t.RadionuclideHalfLife = "6588.0";
  t.RadiopharmaceuticalStartTime = "103500.00 ";
  t.SeriesDate = "20000907";
  t.SeriesTime = "112011.00 ";
  t.AcquisitionDate = "20000907";
  t.AcquisitionTime = "112011.00 ";
  return t;
}

// 71 kg, 388777472 Bq injected at 10:35:00, decay corrected to 11:20:11 (2711 s later).
const double STSDecayedDose = 388777472.0 * std::pow(2.0, -2711.0 / 6588.0);
const double STSFactor = 71.0 * 1000.0 / STSDecayedDose;

void ExpectErrorNaming(const SUVResult& r, const std::string& fragment)
{
  EXPECT_FALSE(r.Valid);
  EXPECT_TRUE(std::isnan(r.Factor));
  EXPECT_NE(r.Error.find(fragment), std::string::npos) << "error: " << r.Error;
}
} // namespace

TEST(SUVTime, DICOMDatesAndTimes)
{
  EXPECT_DOUBLE_EQ(DICOMDateTimeToSeconds("20000907", "112011.00") -
      DICOMDateTimeToSeconds("20000907", "103500.00"),
    2711.0);
  EXPECT_DOUBLE_EQ(DICOMDateTimeToSeconds("", "11:20:11"), 11 * 3600 + 20 * 60 + 11);
  EXPECT_DOUBLE_EQ(DICOMDateTimeToSeconds("", "1120"), 11 * 3600 + 20 * 60);
  EXPECT_DOUBLE_EQ(DICOMDateTimeToSeconds("", "112011.25"), 11 * 3600 + 20 * 60 + 11.25);
  // Across midnight, and a date-time with its UTC offset (ignored).
  EXPECT_DOUBLE_EQ(
    DICOMDateTimeToSeconds("20240102", "001000") - DICOMDateTimeToSeconds("20240101", "235000"),
    1200.0);
  EXPECT_DOUBLE_EQ(DICOMDateTimeToSeconds("20000907112011.5+0200"),
    DICOMDateTimeToSeconds("20000907", "112011.5"));
  EXPECT_DOUBLE_EQ(DICOMDateTimeToSeconds("19700102", "000000"), 86400.0);
  // 2000 is a leap year: 29 February exists.
  EXPECT_DOUBLE_EQ(
    DICOMDateTimeToSeconds("20000301", "00") - DICOMDateTimeToSeconds("20000228", "00"),
    2 * 86400.0);
  EXPECT_TRUE(std::isnan(DICOMDateTimeToSeconds("20000907", "251500")));
  EXPECT_TRUE(std::isnan(DICOMDateTimeToSeconds("20000907", "11201")));
  EXPECT_TRUE(std::isnan(DICOMDateTimeToSeconds("2000097", "112011")));
  EXPECT_TRUE(std::isnan(DICOMDateTimeToSeconds("", "noon")));
  EXPECT_TRUE(std::isnan(dualvis::ParseDecimalString("")));
  EXPECT_TRUE(std::isnan(dualvis::ParseDecimalString("71 kg")));
  EXPECT_DOUBLE_EQ(dualvis::ParseDecimalString(" 3.88777472E8 "), 388777472.0);
}

TEST(SUV, BodyWeightDecayedToSeriesStart)
{
  const SUVResult r = ComputeSUVFactor(STSTags(), SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, STSFactor, 1e-12 * STSFactor);
  EXPECT_DOUBLE_EQ(r.DecayTime, 2711.0);
  EXPECT_NEAR(r.DecayedDose, STSDecayedDose, 1e-3);
  EXPECT_EQ(r.ScanTimeSource, "SeriesTime");
  EXPECT_EQ(r.Units, "g/ml");
  EXPECT_NEAR(r.Factor, 2.42903e-4, 1e-9); // 71000 g / 292.30 MBq
  EXPECT_TRUE(r.Warning.empty()) << r.Warning;
}

TEST(SUV, AdminDecayCorrectionHasNoDecayFactor)
{
  PETTags t = STSTags();
  t.DecayCorrection = "ADMIN";
  t.RadiopharmaceuticalStartTime.clear(); // not needed for ADMIN
  t.RadionuclideHalfLife.clear();
  const SUVResult r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_DOUBLE_EQ(r.Factor, 71000.0 / 388777472.0);
  EXPECT_DOUBLE_EQ(r.DecayTime, 0.0);
}

TEST(SUV, NotDecayCorrectedIsRefused)
{
  PETTags t = STSTags();
  t.DecayCorrection = "NONE";
  ExpectErrorNaming(
    ComputeSUVFactor(t, SUVNormalization::BodyWeight), "DecayCorrection (0054,1102)");
  t = STSTags();
  t.CorrectedImage = "ATTN\\SCAT";
  ExpectErrorNaming(ComputeSUVFactor(t, SUVNormalization::BodyWeight), "does not contain DECY");
  t.CorrectedImage.clear();
  ExpectErrorNaming(
    ComputeSUVFactor(t, SUVNormalization::BodyWeight), "CorrectedImage (0028,0051)");
  t = STSTags();
  t.CorrectedImage = "DECY";
  const SUVResult r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  EXPECT_TRUE(r.Valid);
  EXPECT_NE(r.Warning.find("ATTN"), std::string::npos) << "not attenuation corrected is said";
}

TEST(SUV, MissingTagsAreNamedAndOverridesFillThem)
{
  struct Case
  {
    void (*Clear)(PETTags&);
    const char* Named;
  };
  const Case cases[] = {
    { [](PETTags& t) { t.Units.clear(); }, "Units (0054,1001)" },
    { [](PETTags& t) { t.PatientWeight.clear(); }, "PatientWeight (0010,1030)" },
    { [](PETTags& t) { t.RadionuclideTotalDose.clear(); }, "RadionuclideTotalDose (0018,1074)" },
    { [](PETTags& t) { t.RadionuclideHalfLife = "0"; }, "RadionuclideHalfLife (0018,1075)" },
    { [](PETTags& t) { t.RadiopharmaceuticalStartTime.clear(); },
      "RadiopharmaceuticalStartTime (0018,1072)" },
    { [](PETTags& t)
      {
        t.SeriesTime.clear();
        t.AcquisitionTime.clear();
      },
      "SeriesTime (0008,0031)" },
    { [](PETTags& t) { t.DecayCorrection.clear(); }, "DecayCorrection (0054,1102)" },
  };
  for (const Case& c : cases)
  {
    PETTags t = STSTags();
    c.Clear(t);
    ExpectErrorNaming(ComputeSUVFactor(t, SUVNormalization::BodyWeight), c.Named);
  }

  // What the user supplies takes the tags' place.
  PETTags t = STSTags();
  t.PatientWeight.clear();
  t.RadionuclideTotalDose.clear();
  t.RadiopharmaceuticalStartTime.clear();
  PETOverrides user;
  user.PatientWeight = 71.0;
  user.RadionuclideTotalDose = 388777472.0;
  user.InjectionDateTime = "20000907103500";
  SUVResult r = ComputeSUVFactor(t, SUVNormalization::BodyWeight, user);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, STSFactor, 1e-12 * STSFactor);

  // Overrides also replace tags that are present: 80 kg, injection at 10:50:11 (1800 s).
  user = PETOverrides();
  user.PatientWeight = 80.0;
  user.InjectionDateTime = "105011";
  r = ComputeSUVFactor(STSTags(), SUVNormalization::BodyWeight, user);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 80000.0 / (388777472.0 * std::pow(2.0, -1800.0 / 6588.0)), 1e-15);
  user.InjectionDateTime = "half past ten";
  ExpectErrorNaming(ComputeSUVFactor(STSTags(), SUVNormalization::BodyWeight, user),
    "injection time set on the reader");
}

TEST(SUV, ScanTimeAndInjectionTime)
{
  // A derived series whose SeriesTime is after the acquisition: the acquisition is t0.
  PETTags t = STSTags();
  t.SeriesTime = "130000";
  t.AcquisitionTime = "110500";
  SUVResult r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_EQ(r.ScanTimeSource, "AcquisitionTime");
  EXPECT_DOUBLE_EQ(r.DecayTime, 1800.0);

  // RadiopharmaceuticalStartDateTime wins over StartTime; the day before counts.
  t = STSTags();
  t.RadiopharmaceuticalStartDateTime = "20000906233000";
  r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_DOUBLE_EQ(r.DecayTime, 30 * 60 + 11 * 3600 + 20 * 60 + 11.0);

  // An injection after the scan (a time without a date across midnight) is refused.
  t = STSTags();
  t.RadiopharmaceuticalStartTime = "233000";
  t.SeriesTime = "003000";
  t.AcquisitionTime = "003000";
  ExpectErrorNaming(ComputeSUVFactor(t, SUVNormalization::BodyWeight), "after the scan time");
}

TEST(SUV, LeanBodyMassAndBodySurfaceArea)
{
  // 71 kg, 1.63 m, male. BMI = 71 / 1.63^2 = 26.723; Janmahasatian: 9270 W / (6680 + 216 BMI)
  // = 658170 / 12452.1 = 52.86 kg; James: 1.10 W - 128 (W / H[cm])^2 = 78.1 - 24.29 = 53.81 kg;
  // Du Bois: 0.007184 x 71^0.425 x 163^0.725 = 0.007184 x 6.120 x 40.16 = 1.766 m^2.
  const double bmi = 71.0 / (1.63 * 1.63);
  const double janma = 9270.0 * 71.0 / (6680.0 + 216.0 * bmi);
  const double james = 1.10 * 71.0 - 128.0 * (71.0 / 163.0) * (71.0 / 163.0);
  const double bsa = 0.007184 * std::pow(71.0, 0.425) * std::pow(163.0, 0.725); // m^2
  EXPECT_NEAR(janma, 52.86, 0.01);
  EXPECT_NEAR(james, 53.81, 0.01);
  EXPECT_NEAR(bsa, 1.766, 0.001);
  EXPECT_DOUBLE_EQ(
    dualvis::LeanBodyMass(71, 1.63, 'M', SUVNormalization::LeanBodyMassJanmahasatian), janma);
  EXPECT_DOUBLE_EQ(
    dualvis::LeanBodyMass(71, 1.63, 'M', SUVNormalization::LeanBodyMassJames), james);
  EXPECT_DOUBLE_EQ(
    dualvis::LeanBodyMass(71, 1.63, 'F', SUVNormalization::LeanBodyMassJanmahasatian),
    9270.0 * 71.0 / (8780.0 + 244.0 * bmi));
  EXPECT_DOUBLE_EQ(dualvis::BodySurfaceArea(71, 1.63), bsa);

  SUVResult r = ComputeSUVFactor(STSTags(), SUVNormalization::LeanBodyMassJanmahasatian);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 1000.0 * janma / STSDecayedDose, 1e-15);
  r = ComputeSUVFactor(STSTags(), SUVNormalization::LeanBodyMassJames);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 1000.0 * james / STSDecayedDose, 1e-15);
  r = ComputeSUVFactor(STSTags(), SUVNormalization::BodySurfaceArea);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 1.0e4 * bsa / STSDecayedDose, 1e-13);
  EXPECT_EQ(r.Units, "cm2/ml");

  // Lean body mass needs the sex and the height; a height in cm is read as cm, and said.
  PETTags t = STSTags();
  t.PatientSex = "O";
  ExpectErrorNaming(
    ComputeSUVFactor(t, SUVNormalization::LeanBodyMassJanmahasatian), "PatientSex (0010,0040)");
  PETOverrides user;
  user.PatientSex = "F";
  r = ComputeSUVFactor(t, SUVNormalization::LeanBodyMassJanmahasatian, user);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 9270.0 * 71.0 / (8780.0 + 244.0 * bmi) * 1000.0 / STSDecayedDose, 1e-15);
  t = STSTags();
  t.PatientSize.clear();
  ExpectErrorNaming(
    ComputeSUVFactor(t, SUVNormalization::BodySurfaceArea), "PatientSize (0010,1020)");
  t.PatientSize = "163";
  r = ComputeSUVFactor(t, SUVNormalization::BodySurfaceArea);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 1.0e4 * bsa / STSDecayedDose, 1e-13);
  EXPECT_NE(r.Warning.find("centimetres"), std::string::npos) << r.Warning;
}

TEST(SUV, CountsNeedPhilipsScaleFactors)
{
  PETTags t = STSTags();
  t.Units = "CNTS";
  ExpectErrorNaming(ComputeSUVFactor(t, SUVNormalization::BodyWeight), "(7053,1000)");

  // The activity concentration scale factor turns counts into Bq/ml: any SUV then works.
  t.PhilipsActivityConcentrationScaleFactor = "2.5";
  SUVResult r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_NEAR(r.Factor, 2.5 * STSFactor, 1e-12 * STSFactor);

  // The SUV scale factor alone gives body-weight SUV only.
  t.PhilipsActivityConcentrationScaleFactor.clear();
  t.PhilipsSUVScaleFactor = "0.000612";
  r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_DOUBLE_EQ(r.Factor, 0.000612);
  ExpectErrorNaming(
    ComputeSUVFactor(t, SUVNormalization::LeanBodyMassJanmahasatian), "(7053,1009)");
}

TEST(SUV, GramsPerMillilitreIsSUVAlready)
{
  PETTags t = STSTags();
  t.Units = "GML";
  SUVResult r = ComputeSUVFactor(t, SUVNormalization::BodyWeight);
  ASSERT_TRUE(r.Valid) << r.Error;
  EXPECT_DOUBLE_EQ(r.Factor, 1.0);
  r = ComputeSUVFactor(t, SUVNormalization::LeanBodyMassJames);
  ASSERT_TRUE(r.Valid) << r.Error;
  const double james = 1.10 * 71.0 - 128.0 * (71.0 / 163.0) * (71.0 / 163.0);
  EXPECT_NEAR(r.Factor, james / 71.0, 1e-12);
  t.Units = "PROPCPS";
  ExpectErrorNaming(
    ComputeSUVFactor(t, SUVNormalization::BodyWeight), "'PROPCPS' is not supported");
}
