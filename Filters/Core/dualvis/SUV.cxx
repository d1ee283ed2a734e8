// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/SUV.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace dualvis
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

std::string Upper(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return s;
}

bool AllDigits(const std::string& s)
{
  return !s.empty() &&
    std::all_of(
      s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long DaysFromCivil(long long y, unsigned m, unsigned d)
{
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

// Seconds since 1970-01-01 of a DA value; NaN if it does not parse; 0 if empty.
double DateSeconds(const std::string& value)
{
  std::string s;
  for (char c : TrimDICOMValue(value))
  {
    if (c != '.') // ACR-NEMA's YYYY.MM.DD
    {
      s += c;
    }
  }
  if (s.empty())
  {
    return 0.0;
  }
  if (s.size() != 8 || !AllDigits(s))
  {
    return NaN;
  }
  const long long y = std::atoll(s.substr(0, 4).c_str());
  const unsigned m = static_cast<unsigned>(std::atoi(s.substr(4, 2).c_str()));
  const unsigned d = static_cast<unsigned>(std::atoi(s.substr(6, 2).c_str()));
  if (m < 1 || m > 12 || d < 1 || d > 31)
  {
    return NaN;
  }
  return 86400.0 * static_cast<double>(DaysFromCivil(y, m, d));
}

// Seconds since midnight of a TM value; NaN if it does not parse.
double TimeSeconds(const std::string& value)
{
  std::string s;
  for (char c : TrimDICOMValue(value))
  {
    if (c != ':') // the old HH:MM:SS form
    {
      s += c;
    }
  }
  std::string fraction;
  const std::size_t dot = s.find('.');
  if (dot != std::string::npos)
  {
    fraction = s.substr(dot + 1);
    s = s.substr(0, dot);
  }
  if (!AllDigits(s) || s.size() % 2 != 0 || s.size() > 6 ||
    (!fraction.empty() && !AllDigits(fraction)))
  {
    return NaN;
  }
  const int hh = std::atoi(s.substr(0, 2).c_str());
  const int mm = s.size() >= 4 ? std::atoi(s.substr(2, 2).c_str()) : 0;
  const int ss = s.size() >= 6 ? std::atoi(s.substr(4, 2).c_str()) : 0;
  if (hh > 23 || mm > 59 || ss > 60)
  {
    return NaN;
  }
  const double frac = fraction.empty() ? 0.0 : std::atof(("0." + fraction).c_str());
  return 3600.0 * hh + 60.0 * mm + ss + frac;
}

// A user-supplied time: DT when it holds a date (at least 8 digits before any '.'), else TM
// on @a date.
double UserTimeSeconds(const std::string& value, const std::string& date)
{
  const std::string s = TrimDICOMValue(value);
  const std::size_t dot = s.find('.');
  const std::string head = s.substr(0, dot);
  if (head.find(':') == std::string::npos && head.size() >= 8 && AllDigits(head))
  {
    return DICOMDateTimeToSeconds(s);
  }
  return DICOMDateTimeToSeconds(date, s);
}

std::string Quoted(const std::string& s)
{
  return "'" + TrimDICOMValue(s) + "'";
}

bool HasValue(const std::string& items, const std::string& wanted)
{
  std::stringstream stream(Upper(items));
  std::string item;
  while (std::getline(stream, item, '\\'))
  {
    if (TrimDICOMValue(item) == wanted)
    {
      return true;
    }
  }
  return false;
}

// The patient as SUV sees them: the user's values where set, else the tags'.
struct Patient
{
  double Weight = NaN; // kg
  double Height = NaN; // m (or cm, where the file has it wrong)
  std::string Sex;     // upper case
};

Patient PatientFrom(const PETTags& tags, const PETOverrides& user)
{
  Patient p;
  p.Weight = user.PatientWeight > 0.0 ? user.PatientWeight : ParseDecimalString(tags.PatientWeight);
  p.Height = user.PatientSize > 0.0 ? user.PatientSize : ParseDecimalString(tags.PatientSize);
  p.Sex = Upper(TrimDICOMValue(user.PatientSex.empty() ? tags.PatientSex : user.PatientSex));
  return p;
}

// Body-size normalisation: the mass (g, body weight or lean body mass) or the area (cm^2, body
// surface area) in SUV's numerator. Returns "" or the error; @a warning gets what was assumed.
std::string BodySizeNormalizer(const PETTags& tags, const PETOverrides& user, const Patient& p,
  SUVNormalization type, double& normalizer, std::string& warning)
{
  if (!(p.Weight > 0.0))
  {
    return "PatientWeight (0010,1030) is missing or not positive (" + Quoted(tags.PatientWeight) +
      "): set the patient's weight (kg) on the reader";
  }
  if (type == SUVNormalization::BodyWeight)
  {
    normalizer = 1000.0 * p.Weight;
    return std::string();
  }
  double height = p.Height;
  if (!(height > 0.0))
  {
    return std::string("PatientSize (0010,1020) is missing or not positive (") +
      Quoted(tags.PatientSize) + "): " + SUVNormalizationName(type) +
      " SUV needs the patient's height (m); set it on the reader";
  }
  if (height > 3.0 && height < 300.0 && user.PatientSize <= 0.0)
  {
    warning += "PatientSize " + Quoted(tags.PatientSize) +
      " is not in metres as DICOM says; read it as centimetres. ";
    height /= 100.0;
  }
  if (type == SUVNormalization::BodySurfaceArea)
  {
    normalizer = 1.0e4 * BodySurfaceArea(p.Weight, height); // cm^2
    return std::string();
  }
  if (p.Sex != "M" && p.Sex != "F")
  {
    return "PatientSex (0010,0040) is " + (p.Sex.empty() ? std::string("missing") : Quoted(p.Sex)) +
      ": lean body mass needs M or F; set it on the reader";
  }
  const double lbm = LeanBodyMass(p.Weight, height, p.Sex[0], type);
  if (!(lbm > 0.0))
  {
    return std::string(SUVNormalizationName(type)) + " gives a lean body mass of " +
      std::to_string(lbm) + " kg for weight " + std::to_string(p.Weight) + " kg and height " +
      std::to_string(height) + " m; use another SUV normalisation";
  }
  normalizer = 1000.0 * lbm;
  return std::string();
}

// Units and scale: what the rescaled pixel values are. Either activity, ToBqml turning them
// into Bq/ml (BQML; Philips CNTS with the activity concentration scale factor), or body-weight
// SUV already, times BodyWeightFactor (GML; Philips CNTS with the SUV scale factor, which
// gives body-weight SUV only).
struct PixelScale
{
  double ToBqml = 1.0;
  bool IsBodyWeightSUV = false;
  double BodyWeightFactor = 1.0;
  std::string ScanTimeSource; // "Philips (7053,1000)" where that factor is used
};

std::string UnitsAndScale(const PETTags& tags, SUVNormalization type, PixelScale& scale)
{
  const std::string units = Upper(TrimDICOMValue(tags.Units));
  if (units.empty())
  {
    return "Units (0054,1001) is missing: the pixel values' units are unknown";
  }
  if (units == "GML")
  {
    scale.IsBodyWeightSUV = true;
    return std::string();
  }
  if (units == "BQML")
  {
    return std::string();
  }
  if (units != "CNTS")
  {
    return "Units (0054,1001) " + Quoted(units) +
      " is not supported for SUV (BQML, CNTS with Philips scale factors, or GML)";
  }
  const double activityScale = ParseDecimalString(tags.PhilipsActivityConcentrationScaleFactor);
  const double suvScale = ParseDecimalString(tags.PhilipsSUVScaleFactor);
  if (activityScale > 0.0)
  {
    scale.ToBqml = activityScale;
    return std::string();
  }
  if (suvScale > 0.0 && type == SUVNormalization::BodyWeight)
  {
    scale.IsBodyWeightSUV = true;
    scale.BodyWeightFactor = suvScale;
    scale.ScanTimeSource = "Philips (7053,1000)";
    return std::string();
  }
  if (suvScale > 0.0)
  {
    return std::string("Units CNTS: only Philips' private SUV scale factor (7053,1000) is "
                       "present, which gives body-weight SUV; ") +
      SUVNormalizationName(type) +
      " SUV needs the activity concentration scale factor (7053,1009), which is missing";
  }
  return "Units CNTS: Philips' private SUV scale factor (7053,1000) and activity "
         "concentration scale factor (7053,1009) are missing, so counts cannot be "
         "converted to activity; no other vendor's counts are supported";
}

// The images must be decay corrected (DECY); without attenuation correction (ATTN) SUV is
// computed with a warning.
std::string CheckCorrections(const PETTags& tags, std::string& warning)
{
  const std::string corrected = TrimDICOMValue(tags.CorrectedImage);
  if (corrected.empty())
  {
    return "CorrectedImage (0028,0051) is missing: cannot tell whether the images are "
           "decay corrected (DECY)";
  }
  if (!HasValue(corrected, "DECY"))
  {
    return "CorrectedImage (0028,0051) " + Quoted(corrected) +
      " does not contain DECY: the images are not decay corrected";
  }
  if (!HasValue(corrected, "ATTN"))
  {
    warning += "CorrectedImage (0028,0051) " + Quoted(corrected) +
      " does not contain ATTN: the images are not attenuation corrected, SUV is not "
      "quantitative. ";
  }
  return std::string();
}

// t0 of DecayCorrection START, in seconds: the user's scan time, else the series start
// (SeriesDate/Time) unless the series time is missing or after the earliest acquisition (a
// derived series), then the earliest acquisition. @a source says which.
std::string ScanTime(const PETTags& tags, const PETOverrides& user, const std::string& seriesDate,
  double& scan, std::string& source)
{
  const double series = TrimDICOMValue(tags.SeriesTime).empty()
    ? NaN
    : DICOMDateTimeToSeconds(seriesDate, tags.SeriesTime);
  const std::string acqDate =
    TrimDICOMValue(tags.AcquisitionDate).empty() ? tags.SeriesDate : tags.AcquisitionDate;
  const double acquisition = TrimDICOMValue(tags.AcquisitionTime).empty()
    ? NaN
    : DICOMDateTimeToSeconds(acqDate, tags.AcquisitionTime);
  if (!TrimDICOMValue(user.ScanDateTime).empty())
  {
    scan = UserTimeSeconds(user.ScanDateTime, seriesDate);
    source = "user";
    if (std::isnan(scan))
    {
      return "the scan time set on the reader " + Quoted(user.ScanDateTime) +
        " is not a DICOM DT (YYYYMMDDHHMMSS) or TM (HHMMSS) value";
    }
    return std::string();
  }
  if (!std::isnan(series) && (std::isnan(acquisition) || series <= acquisition))
  {
    scan = series;
    source = "SeriesTime";
    return std::string();
  }
  if (!std::isnan(acquisition))
  {
    scan = acquisition;
    source = "AcquisitionTime";
    return std::string();
  }
  return "SeriesTime (0008,0031) and AcquisitionTime (0008,0032) are missing or do not "
         "parse (" +
    Quoted(tags.SeriesTime) + ", " + Quoted(tags.AcquisitionTime) +
    "): the time the images are decay corrected to is unknown; set the scan time on the "
    "reader";
}

// The injection, in seconds: the user's, else RadiopharmaceuticalStartDateTime, else
// RadiopharmaceuticalStartTime on the series' day.
std::string InjectionTime(
  const PETTags& tags, const PETOverrides& user, const std::string& seriesDate, double& injection)
{
  if (!TrimDICOMValue(user.InjectionDateTime).empty())
  {
    injection = UserTimeSeconds(user.InjectionDateTime, seriesDate);
    return std::isnan(injection) ? "the injection time set on the reader " +
        Quoted(user.InjectionDateTime) + " is not a DICOM DT (YYYYMMDDHHMMSS) or TM (HHMMSS) value"
                                 : std::string();
  }
  if (!TrimDICOMValue(tags.RadiopharmaceuticalStartDateTime).empty())
  {
    injection = DICOMDateTimeToSeconds(tags.RadiopharmaceuticalStartDateTime);
    return std::isnan(injection) ? "RadiopharmaceuticalStartDateTime (0018,1078) " +
        Quoted(tags.RadiopharmaceuticalStartDateTime) + " does not parse as a DICOM DT value"
                                 : std::string();
  }
  if (!TrimDICOMValue(tags.RadiopharmaceuticalStartTime).empty())
  {
    // A time without a date: the injection is taken to be on the series' day.
    injection = DICOMDateTimeToSeconds(seriesDate, tags.RadiopharmaceuticalStartTime);
    return std::isnan(injection) ? "RadiopharmaceuticalStartTime (0018,1072) " +
        Quoted(tags.RadiopharmaceuticalStartTime) + " does not parse as a DICOM TM value"
                                 : std::string();
  }
  return "RadiopharmaceuticalStartTime (0018,1072) and RadiopharmaceuticalStartDateTime "
         "(0018,1078) are missing: the injection time is unknown; set it on the reader";
}

// Decay time: the dose left at t0 (DecayCorrection START: decayed from the injection to the
// scan time; ADMIN: the injected dose). Fills the result's DecayTime, DecayedDose and
// ScanTimeSource; returns "" or the error.
std::string DecayedDose(const PETTags& tags, const PETOverrides& user, double dose, SUVResult& r)
{
  const std::string decay = Upper(TrimDICOMValue(tags.DecayCorrection));
  if (decay == "ADMIN")
  {
    r.DecayTime = 0.0;
    r.DecayedDose = dose;
    return std::string();
  }
  if (decay != "START")
  {
    return "DecayCorrection (0054,1102) is " +
      (decay.empty() ? std::string("missing") : Quoted(decay)) +
      ": SUV needs images decay corrected to the scan start (START) or to the injection "
      "(ADMIN)";
  }
  const double halfLife = user.RadionuclideHalfLife > 0.0
    ? user.RadionuclideHalfLife
    : ParseDecimalString(tags.RadionuclideHalfLife);
  if (!(halfLife > 0.0))
  {
    return "RadionuclideHalfLife (0018,1075) is missing or not positive (" +
      Quoted(tags.RadionuclideHalfLife) + "): set the half-life (s) on the reader";
  }
  const std::string seriesDate =
    TrimDICOMValue(tags.SeriesDate).empty() ? tags.AcquisitionDate : tags.SeriesDate;
  double scan = NaN, injection = NaN;
  std::string error = ScanTime(tags, user, seriesDate, scan, r.ScanTimeSource);
  if (error.empty())
  {
    error = InjectionTime(tags, user, seriesDate, injection);
  }
  if (!error.empty())
  {
    return error;
  }
  r.DecayTime = scan - injection;
  if (r.DecayTime < 0.0)
  {
    return "the injection (RadiopharmaceuticalStart(Date)Time) is " + std::to_string(-r.DecayTime) +
      " s after the scan time (" + r.ScanTimeSource +
      "); with a time but no date, an injection before midnight cannot be told apart: set "
      "the injection date and time on the reader";
  }
  r.DecayedDose = dose * std::exp2(-r.DecayTime / halfLife);
  return std::string();
}
} // namespace

const char* SUVNormalizationName(SUVNormalization type)
{
  switch (type)
  {
    case SUVNormalization::BodyWeight:
      return "BodyWeight";
    case SUVNormalization::LeanBodyMassJanmahasatian:
      return "LeanBodyMassJanmahasatian";
    case SUVNormalization::LeanBodyMassJames:
      return "LeanBodyMassJames";
    case SUVNormalization::BodySurfaceArea:
      return "BodySurfaceArea";
  }
  return "Unknown";
}

double ParseDecimalString(const std::string& value)
{
  const std::string s = TrimDICOMValue(value);
  if (s.empty())
  {
    return NaN;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || TrimDICOMValue(end) != "" || !std::isfinite(v))
  {
    return NaN;
  }
  return v;
}

double DICOMDateTimeToSeconds(const std::string& date, const std::string& time)
{
  const double d = DateSeconds(date);
  const double t = TimeSeconds(time);
  return d + t; // NaN propagates
}

double DICOMDateTimeToSeconds(const std::string& dateTime)
{
  std::string s = TrimDICOMValue(dateTime);
  // A UTC offset (&ZZXX) follows the time; dates and times never hold '+' or '-'.
  const std::size_t offset = s.find_first_of("+-");
  if (offset != std::string::npos)
  {
    s = s.substr(0, offset);
  }
  if (s.size() < 8)
  {
    return NaN;
  }
  const std::string time = s.size() > 8 ? s.substr(8) : "00";
  return DICOMDateTimeToSeconds(s.substr(0, 8), time);
}

double LeanBodyMass(double weightKg, double heightM, char sex, SUVNormalization formula)
{
  const bool male = sex == 'M' || sex == 'm';
  const bool female = sex == 'F' || sex == 'f';
  if ((!male && !female) || !(weightKg > 0.0) || !(heightM > 0.0))
  {
    return NaN;
  }
  if (formula == SUVNormalization::LeanBodyMassJames)
  {
    const double ratio = weightKg / (100.0 * heightM); // kg per cm
    return male ? 1.10 * weightKg - 128.0 * ratio * ratio : 1.07 * weightKg - 148.0 * ratio * ratio;
  }
  const double bmi = weightKg / (heightM * heightM);
  return male ? 9270.0 * weightKg / (6680.0 + 216.0 * bmi)
              : 9270.0 * weightKg / (8780.0 + 244.0 * bmi);
}

double BodySurfaceArea(double weightKg, double heightM)
{
  if (!(weightKg > 0.0) || !(heightM > 0.0))
  {
    return NaN;
  }
  return 0.007184 * std::pow(weightKg, 0.425) * std::pow(100.0 * heightM, 0.725);
}

SUVResult ComputeSUVFactor(const PETTags& tags, SUVNormalization type, const PETOverrides& user)
{
  SUVResult r;
  const auto fail = [&r](const std::string& message)
  {
    r.Valid = false;
    r.Factor = NaN;
    r.Error = message;
    return r;
  };
  r.Units = type == SUVNormalization::BodySurfaceArea ? "cm2/ml" : "g/ml";

  PixelScale scale;
  std::string error = UnitsAndScale(tags, type, scale);
  if (!error.empty())
  {
    return fail(error);
  }
  const Patient patient = PatientFrom(tags, user);
  double normalizer = 0.0;
  if (scale.IsBodyWeightSUV)
  {
    // Body-weight SUV already: only a change of normaliser is left.
    if (type == SUVNormalization::BodyWeight)
    {
      r.Valid = true;
      r.Factor = scale.BodyWeightFactor;
      r.NormalizingMass = patient.Weight > 0.0 ? 1000.0 * patient.Weight : 0.0;
      r.ScanTimeSource = scale.ScanTimeSource;
      return r;
    }
    error = BodySizeNormalizer(tags, user, patient, type, normalizer, r.Warning);
    if (!error.empty())
    {
      return fail(error);
    }
    r.Valid = true;
    r.NormalizingMass = normalizer;
    r.Factor = scale.BodyWeightFactor * normalizer / (1000.0 * patient.Weight);
    return r;
  }

  error = BodySizeNormalizer(tags, user, patient, type, normalizer, r.Warning);
  if (!error.empty())
  {
    return fail(error);
  }
  r.NormalizingMass = normalizer;
  const double dose = user.RadionuclideTotalDose > 0.0
    ? user.RadionuclideTotalDose
    : ParseDecimalString(tags.RadionuclideTotalDose);
  if (!(dose > 0.0))
  {
    return fail("RadionuclideTotalDose (0018,1074) is missing or not positive (" +
      Quoted(tags.RadionuclideTotalDose) + "): set the injected dose (Bq) on the reader");
  }
  error = CheckCorrections(tags, r.Warning);
  if (error.empty())
  {
    error = DecayedDose(tags, user, dose, r);
  }
  if (!error.empty())
  {
    return fail(error);
  }
  r.Valid = true;
  r.Factor = normalizer * scale.ToBqml / r.DecayedDose;
  return r;
}

std::string TrimDICOMValue(const std::string& s)
{
  std::size_t b = 0, e = s.size();
  while (b < e && (std::isspace(static_cast<unsigned char>(s[b])) || s[b] == '\0'))
  {
    ++b;
  }
  while (e > b && (std::isspace(static_cast<unsigned char>(s[e - 1])) || s[e - 1] == '\0'))
  {
    --e;
  }
  return s.substr(b, e - b);
}

} // namespace dualvis
