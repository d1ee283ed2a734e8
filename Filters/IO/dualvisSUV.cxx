#include "dualvisSUV.h"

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

  const std::string units = Upper(TrimDICOMValue(tags.Units));
  if (units.empty())
  {
    return fail("Units (0054,1001) is missing: the pixel values' units are unknown");
  }

  // The mass (g) or area (cm^2) in the numerator; needed by every path but GML body weight.
  double weight =
    user.PatientWeight > 0.0 ? user.PatientWeight : ParseDecimalString(tags.PatientWeight);
  double height = user.PatientSize > 0.0 ? user.PatientSize : ParseDecimalString(tags.PatientSize);
  const std::string sexText =
    Upper(TrimDICOMValue(user.PatientSex.empty() ? tags.PatientSex : user.PatientSex));
  const auto normalizingMass = [&](double& mass) -> bool
  {
    if (!(weight > 0.0))
    {
      fail("PatientWeight (0010,1030) is missing or not positive (" + Quoted(tags.PatientWeight) +
        "): set the patient's weight (kg) on the reader");
      return false;
    }
    if (type == SUVNormalization::BodyWeight)
    {
      mass = 1000.0 * weight;
      return true;
    }
    if (!(height > 0.0))
    {
      fail(std::string("PatientSize (0010,1020) is missing or not positive (") +
        Quoted(tags.PatientSize) + "): " + SUVNormalizationName(type) +
        " SUV needs the patient's height (m); set it on the reader");
      return false;
    }
    if (height > 3.0 && height < 300.0 && user.PatientSize <= 0.0)
    {
      r.Warning += "PatientSize " + Quoted(tags.PatientSize) +
        " is not in metres as DICOM says; read it as centimetres. ";
      height /= 100.0;
    }
    if (type == SUVNormalization::BodySurfaceArea)
    {
      mass = 1.0e4 * BodySurfaceArea(weight, height); // cm^2
      return true;
    }
    if (sexText != "M" && sexText != "F")
    {
      fail("PatientSex (0010,0040) is " +
        (sexText.empty() ? std::string("missing") : Quoted(sexText)) +
        ": lean body mass needs M or F; set it on the reader");
      return false;
    }
    const double lbm = LeanBodyMass(weight, height, sexText[0], type);
    if (!(lbm > 0.0))
    {
      fail(std::string(SUVNormalizationName(type)) + " gives a lean body mass of " +
        std::to_string(lbm) + " kg for weight " + std::to_string(weight) + " kg and height " +
        std::to_string(height) + " m; use another SUV normalisation");
      return false;
    }
    mass = 1000.0 * lbm;
    return true;
  };

  if (units == "GML")
  {
    // Already body-weight SUV: only a change of normaliser is left.
    if (type == SUVNormalization::BodyWeight)
    {
      r.Valid = true;
      r.Factor = 1.0;
      r.NormalizingMass = weight > 0.0 ? 1000.0 * weight : 0.0;
      return r;
    }
    double mass = 0.0;
    if (!normalizingMass(mass))
    {
      return r;
    }
    r.Valid = true;
    r.NormalizingMass = mass;
    r.Factor = mass / (1000.0 * weight);
    return r;
  }

  double toBqml = 1.0; // pixel value -> Bq/ml
  if (units == "CNTS")
  {
    const double activityScale = ParseDecimalString(tags.PhilipsActivityConcentrationScaleFactor);
    const double suvScale = ParseDecimalString(tags.PhilipsSUVScaleFactor);
    if (activityScale > 0.0)
    {
      toBqml = activityScale;
    }
    else if (suvScale > 0.0 && type == SUVNormalization::BodyWeight)
    {
      r.Valid = true;
      r.Factor = suvScale;
      r.NormalizingMass = weight > 0.0 ? 1000.0 * weight : 0.0;
      r.ScanTimeSource = "Philips (7053,1000)";
      return r;
    }
    else if (suvScale > 0.0)
    {
      return fail(std::string("Units CNTS: only Philips' private SUV scale factor (7053,1000) is "
                              "present, which gives body-weight SUV; ") +
        SUVNormalizationName(type) +
        " SUV needs the activity concentration scale factor (7053,1009), which is missing");
    }
    else
    {
      return fail("Units CNTS: Philips' private SUV scale factor (7053,1000) and activity "
                  "concentration scale factor (7053,1009) are missing, so counts cannot be "
                  "converted to activity; no other vendor's counts are supported");
    }
  }
  else if (units != "BQML")
  {
    return fail("Units (0054,1001) " + Quoted(units) +
      " is not supported for SUV (BQML, CNTS with Philips scale factors, or GML)");
  }

  double mass = 0.0;
  if (!normalizingMass(mass))
  {
    return r;
  }
  r.NormalizingMass = mass;

  const double dose = user.RadionuclideTotalDose > 0.0
    ? user.RadionuclideTotalDose
    : ParseDecimalString(tags.RadionuclideTotalDose);
  if (!(dose > 0.0))
  {
    return fail("RadionuclideTotalDose (0018,1074) is missing or not positive (" +
      Quoted(tags.RadionuclideTotalDose) + "): set the injected dose (Bq) on the reader");
  }

  const std::string corrected = TrimDICOMValue(tags.CorrectedImage);
  if (corrected.empty())
  {
    return fail("CorrectedImage (0028,0051) is missing: cannot tell whether the images are "
                "decay corrected (DECY)");
  }
  if (!HasValue(corrected, "DECY"))
  {
    return fail("CorrectedImage (0028,0051) " + Quoted(corrected) +
      " does not contain DECY: the images are not decay corrected");
  }
  if (!HasValue(corrected, "ATTN"))
  {
    r.Warning += "CorrectedImage (0028,0051) " + Quoted(corrected) +
      " does not contain ATTN: the images are not attenuation corrected, SUV is not "
      "quantitative. ";
  }

  const std::string decay = Upper(TrimDICOMValue(tags.DecayCorrection));
  if (decay == "ADMIN")
  {
    r.DecayTime = 0.0;
    r.DecayedDose = dose;
  }
  else if (decay == "START")
  {
    const double halfLife = user.RadionuclideHalfLife > 0.0
      ? user.RadionuclideHalfLife
      : ParseDecimalString(tags.RadionuclideHalfLife);
    if (!(halfLife > 0.0))
    {
      return fail("RadionuclideHalfLife (0018,1075) is missing or not positive (" +
        Quoted(tags.RadionuclideHalfLife) + "): set the half-life (s) on the reader");
    }
    // t0: the series start (SeriesDate/Time) unless the series time is missing or after the
    // earliest acquisition (a derived series), then the earliest acquisition.
    const std::string seriesDate =
      TrimDICOMValue(tags.SeriesDate).empty() ? tags.AcquisitionDate : tags.SeriesDate;
    const double series = TrimDICOMValue(tags.SeriesTime).empty()
      ? NaN
      : DICOMDateTimeToSeconds(seriesDate, tags.SeriesTime);
    const std::string acqDate =
      TrimDICOMValue(tags.AcquisitionDate).empty() ? tags.SeriesDate : tags.AcquisitionDate;
    const double acquisition = TrimDICOMValue(tags.AcquisitionTime).empty()
      ? NaN
      : DICOMDateTimeToSeconds(acqDate, tags.AcquisitionTime);
    double scan = NaN;
    if (!TrimDICOMValue(user.ScanDateTime).empty())
    {
      scan = UserTimeSeconds(user.ScanDateTime, seriesDate);
      r.ScanTimeSource = "user";
      if (std::isnan(scan))
      {
        return fail("the scan time set on the reader " + Quoted(user.ScanDateTime) +
          " is not a DICOM DT (YYYYMMDDHHMMSS) or TM (HHMMSS) value");
      }
    }
    else if (!std::isnan(series) && (std::isnan(acquisition) || series <= acquisition))
    {
      scan = series;
      r.ScanTimeSource = "SeriesTime";
    }
    else if (!std::isnan(acquisition))
    {
      scan = acquisition;
      r.ScanTimeSource = "AcquisitionTime";
    }
    else
    {
      return fail("SeriesTime (0008,0031) and AcquisitionTime (0008,0032) are missing or do not "
                  "parse (" +
        Quoted(tags.SeriesTime) + ", " + Quoted(tags.AcquisitionTime) +
        "): the time the images are decay corrected to is unknown; set the scan time on the "
        "reader");
    }

    double injection = NaN;
    if (!TrimDICOMValue(user.InjectionDateTime).empty())
    {
      injection = UserTimeSeconds(user.InjectionDateTime, seriesDate);
      if (std::isnan(injection))
      {
        return fail("the injection time set on the reader " + Quoted(user.InjectionDateTime) +
          " is not a DICOM DT (YYYYMMDDHHMMSS) or TM (HHMMSS) value");
      }
    }
    else if (!TrimDICOMValue(tags.RadiopharmaceuticalStartDateTime).empty())
    {
      injection = DICOMDateTimeToSeconds(tags.RadiopharmaceuticalStartDateTime);
      if (std::isnan(injection))
      {
        return fail("RadiopharmaceuticalStartDateTime (0018,1078) " +
          Quoted(tags.RadiopharmaceuticalStartDateTime) + " does not parse as a DICOM DT value");
      }
    }
    else if (!TrimDICOMValue(tags.RadiopharmaceuticalStartTime).empty())
    {
      // A time without a date: the injection is taken to be on the series' day.
      injection = DICOMDateTimeToSeconds(seriesDate, tags.RadiopharmaceuticalStartTime);
      if (std::isnan(injection))
      {
        return fail("RadiopharmaceuticalStartTime (0018,1072) " +
          Quoted(tags.RadiopharmaceuticalStartTime) + " does not parse as a DICOM TM value");
      }
    }
    else
    {
      return fail("RadiopharmaceuticalStartTime (0018,1072) and RadiopharmaceuticalStartDateTime "
                  "(0018,1078) are missing: the injection time is unknown; set it on the reader");
    }

    r.DecayTime = scan - injection;
    if (r.DecayTime < 0.0)
    {
      return fail("the injection (RadiopharmaceuticalStart(Date)Time) is " +
        std::to_string(-r.DecayTime) + " s after the scan time (" + r.ScanTimeSource +
        "); with a time but no date, an injection before midnight cannot be told apart: set "
        "the injection date and time on the reader");
    }
    r.DecayedDose = dose * std::exp2(-r.DecayTime / halfLife);
  }
  else
  {
    return fail("DecayCorrection (0054,1102) is " +
      (decay.empty() ? std::string("missing") : Quoted(decay)) +
      ": SUV needs images decay corrected to the scan start (START) or to the injection "
      "(ADMIN)");
  }

  r.Valid = true;
  r.Factor = mass * toBqml / r.DecayedDose;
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
