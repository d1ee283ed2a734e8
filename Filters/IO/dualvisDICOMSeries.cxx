#include "dualvisDICOMSeries.h"

#include <gdcmDataSet.h>
#include <gdcmFile.h>
#include <gdcmFileMetaInformation.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmItem.h>
#include <gdcmPixelFormat.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

namespace dualvis
{
namespace dicom
{
namespace
{

// GDCM writes its warnings and errors to std::cerr; keep them for our own messages instead.
class CaptureGDCMMessages
{
public:
  CaptureGDCMMessages()
  {
    gdcm::Trace::SetWarningStream(this->Stream);
    gdcm::Trace::SetErrorStream(this->Stream);
    gdcm::Trace::SetDebugStream(this->Stream);
  }
  ~CaptureGDCMMessages()
  {
    gdcm::Trace::SetWarningStream(std::cerr);
    gdcm::Trace::SetErrorStream(std::cerr);
    gdcm::Trace::SetDebugStream(std::cerr);
  }
  CaptureGDCMMessages(const CaptureGDCMMessages&) = delete;
  void operator=(const CaptureGDCMMessages&) = delete;

  // The first line GDCM wrote, for a message ("" if none).
  std::string First() const
  {
    std::string text = this->Stream.str();
    const std::size_t eol = text.find('\n');
    return eol == std::string::npos ? text : text.substr(0, eol);
  }

private:
  std::ostringstream Stream;
};

// Text of a data element of @a ds ("" if absent or empty); binary VRs go through the
// dictionary (StringFilter), so implicit-VR files work too.
std::string Text(const gdcm::StringFilter& filter, const gdcm::DataSet& ds, const gdcm::Tag& tag)
{
  if (!ds.FindDataElement(tag))
  {
    return std::string();
  }
  const gdcm::DataElement& de = ds.GetDataElement(tag);
  if (de.IsEmpty())
  {
    return std::string();
  }
  return TrimDICOMValue(filter.ToString(de));
}

// Backslash-separated numbers; false unless exactly @a n parse.
bool Numbers(const std::string& text, double* out, int n)
{
  std::stringstream stream(text);
  std::string item;
  int count = 0;
  while (std::getline(stream, item, '\\'))
  {
    const double v = ParseDecimalString(item);
    if (std::isnan(v) || count >= n)
    {
      return false;
    }
    out[count++] = v;
  }
  return count == n;
}

int Integer(const std::string& text, int fallback)
{
  const double v = ParseDecimalString(text);
  return std::isnan(v) ? fallback : static_cast<int>(std::lround(v));
}

// Philips' PET private group (7053,xx00) and (7053,xx09): find the creator's block.
void ReadPhilipsScaleFactors(
  const gdcm::StringFilter& filter, const gdcm::DataSet& ds, PETTags& pet)
{
  for (uint16_t block = 0x10; block <= 0xFF; ++block)
  {
    std::string creator = Text(filter, ds, gdcm::Tag(0x7053, block));
    std::transform(creator.begin(), creator.end(), creator.begin(),
      [](char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); });
    if (creator.find("PHILIPS") == std::string::npos)
    {
      continue;
    }
    const uint16_t base = static_cast<uint16_t>(block << 8);
    const auto value = [&](uint16_t offset)
    {
      const gdcm::Tag tag(0x7053, static_cast<uint16_t>(base | offset));
      if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty())
      {
        return std::string();
      }
      const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
      return bv ? TrimDICOMValue(std::string(bv->GetPointer(), bv->GetLength())) : std::string();
    };
    pet.PhilipsSUVScaleFactor = value(0x00);
    pet.PhilipsActivityConcentrationScaleFactor = value(0x09);
    return;
  }
}

void ReadPETTags(const gdcm::StringFilter& filter, const gdcm::DataSet& ds, PETTags& pet)
{
  pet.Units = Text(filter, ds, gdcm::Tag(0x0054, 0x1001));
  pet.DecayCorrection = Text(filter, ds, gdcm::Tag(0x0054, 0x1102));
  pet.CorrectedImage = Text(filter, ds, gdcm::Tag(0x0028, 0x0051));
  pet.PatientWeight = Text(filter, ds, gdcm::Tag(0x0010, 0x1030));
  pet.PatientSize = Text(filter, ds, gdcm::Tag(0x0010, 0x1020));
  pet.PatientSex = Text(filter, ds, gdcm::Tag(0x0010, 0x0040));
  pet.SeriesDate = Text(filter, ds, gdcm::Tag(0x0008, 0x0021));
  pet.SeriesTime = Text(filter, ds, gdcm::Tag(0x0008, 0x0031));
  pet.AcquisitionDate = Text(filter, ds, gdcm::Tag(0x0008, 0x0022));
  pet.AcquisitionTime = Text(filter, ds, gdcm::Tag(0x0008, 0x0032));
  const gdcm::Tag sequenceTag(0x0054, 0x0016); // RadiopharmaceuticalInformationSequence
  if (ds.FindDataElement(sequenceTag))
  {
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(sequenceTag).GetValueAsSQ();
    if (sq && sq->GetNumberOfItems() > 0)
    {
      const gdcm::DataSet& item = sq->GetItem(1).GetNestedDataSet();
      pet.RadionuclideTotalDose = Text(filter, item, gdcm::Tag(0x0018, 0x1074));
      pet.RadionuclideHalfLife = Text(filter, item, gdcm::Tag(0x0018, 0x1075));
      pet.RadiopharmaceuticalStartTime = Text(filter, item, gdcm::Tag(0x0018, 0x1072));
      pet.RadiopharmaceuticalStartDateTime = Text(filter, item, gdcm::Tag(0x0018, 0x1078));
    }
  }
  ReadPhilipsScaleFactors(filter, ds, pet);
}

template <typename T>
void Rescale(const char* buffer, std::size_t count, double slope, double intercept, float* out)
{
  const T* values = reinterpret_cast<const T*>(buffer);
  for (std::size_t i = 0; i < count; ++i)
  {
    out[i] = static_cast<float>(slope * static_cast<double>(values[i]) + intercept);
  }
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Walks a Part 10 file's elements (lengths, items, sequences, encapsulated fragments) without
// reading their values, to make sure that everything the file announces is in it. Debian's
// GDCM is built with assertions on, and a truncated or damaged stream makes it abort the
// process; files are checked here before GDCM sees them.
class StructureCheck
{
public:
  explicit StructureCheck(const std::string& path)
    : In(path, std::ios::binary)
  {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    this->Size = ec ? 0 : static_cast<uint64_t>(size);
  }

  // "" if the file holds all it announces, else what is wrong. @a syntax gets the UID.
  std::string Run(std::string& syntax)
  {
    char magic[4] = {};
    if (!this->In || this->Size < 132 || !this->Seek(128) || !this->Read(magic, 4) ||
      std::memcmp(magic, "DICM", 4) != 0)
    {
      return "no DICOM preamble ('DICM' at byte 128)";
    }
    // File meta information: explicit VR little endian, group 0002, as long as its group
    // length says.
    uint64_t metaEnd = 0;
    while (this->Position < this->Size)
    {
      uint16_t group = 0, element = 0;
      const uint64_t start = this->Position;
      if (!this->U16(group, false) || !this->U16(element, false))
      {
        return this->Truncated();
      }
      if (group != 0x0002)
      {
        this->Seek(start);
        break;
      }
      uint32_t length = 0;
      bool undefined = false;
      std::string vr;
      if (!this->ExplicitHeader(vr, length, undefined, false))
      {
        return this->Truncated();
      }
      if (undefined)
      {
        return "damaged: an undefined length in the file meta information";
      }
      if (element == 0x0000 && length == 4)
      {
        uint32_t groupLength = 0;
        if (!this->U32(groupLength, false))
        {
          return this->Truncated();
        }
        metaEnd = this->Position + groupLength;
      }
      else if (element == 0x0010)
      {
        std::string value(length, '\0');
        if (!this->Read(&value[0], length))
        {
          return this->Truncated();
        }
        syntax = TrimDICOMValue(value);
      }
      else if (!this->Skip(length))
      {
        return this->Truncated();
      }
    }
    if (metaEnd > this->Size || this->Position < metaEnd)
    {
      return this->Truncated();
    }
    if (syntax.empty())
    {
      return "no TransferSyntaxUID (0002,0010) in the file meta information";
    }
    if (this->Size - this->Position < 8)
    {
      return "truncated: no dataset after the file meta information";
    }
    if (syntax == "1.2.840.10008.1.2.1.99")
    {
      return std::string(); // deflated: the dataset is a zlib stream, left to GDCM
    }
    const bool implicit = syntax == "1.2.840.10008.1.2";
    const bool big = syntax == "1.2.840.10008.1.2.2";
    if (!this->DataSet(this->Size, implicit, big, 0, false))
    {
      return this->Error;
    }
    if (this->SawRows && !this->SawPixels)
    {
      return "truncated: an image header (Rows) without pixel data after it";
    }
    return std::string();
  }

private:
  std::ifstream In;
  uint64_t Size = 0;
  uint64_t Position = 0;
  std::string Error;
  bool SawRows = false;   // (0028,0010) at the top level
  bool SawPixels = false; // (7FE0,0010) at the top level

public:
  /// Encapsulated pixel data: file offset and length of each fragment (the first item, the
  /// basic offset table, left out).
  std::vector<std::pair<uint64_t, uint32_t>> Fragments;

private:
  std::string Truncated()
  {
    if (this->Error.empty())
    {
      this->Error = "truncated: the file ends at byte " + std::to_string(this->Size) +
        " inside an element that needs more";
    }
    return this->Error;
  }
  bool Short()
  {
    this->Truncated();
    return false;
  }
  bool Fail(const std::string& why)
  {
    if (this->Error.empty())
    {
      this->Error = why + " at byte " + std::to_string(this->Position);
    }
    return false;
  }
  bool Seek(uint64_t to)
  {
    if (to > this->Size)
    {
      return false;
    }
    this->In.clear();
    this->In.seekg(static_cast<std::streamoff>(to));
    this->Position = to;
    return static_cast<bool>(this->In);
  }
  bool Skip(uint64_t n)
  {
    return this->Position + n <= this->Size && this->Seek(this->Position + n);
  }
  bool Read(char* out, uint64_t n)
  {
    if (this->Position + n > this->Size)
    {
      return false;
    }
    this->In.read(out, static_cast<std::streamsize>(n));
    this->Position += n;
    return static_cast<uint64_t>(this->In.gcount()) == n;
  }
  bool U16(uint16_t& v, bool big)
  {
    unsigned char b[2];
    if (!this->Read(reinterpret_cast<char*>(b), 2))
    {
      return false;
    }
    v = big ? static_cast<uint16_t>(b[0] << 8 | b[1]) : static_cast<uint16_t>(b[1] << 8 | b[0]);
    return true;
  }
  bool U32(uint32_t& v, bool big)
  {
    unsigned char b[4];
    if (!this->Read(reinterpret_cast<char*>(b), 4))
    {
      return false;
    }
    v = big ? (uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | b[3])
            : (uint32_t(b[3]) << 24 | uint32_t(b[2]) << 16 | uint32_t(b[1]) << 8 | b[0]);
    return true;
  }
  bool ExplicitHeader(std::string& vr, uint32_t& length, bool& undefined, bool big)
  {
    char code[2];
    if (!this->Read(code, 2))
    {
      return false;
    }
    if (!std::isupper(static_cast<unsigned char>(code[0])) ||
      !std::isupper(static_cast<unsigned char>(code[1])))
    {
      return this->Fail("damaged: an element has no valid VR");
    }
    vr.assign(code, 2);
    static const std::set<std::string> longForm = { "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV",
      "UC", "UN", "UR", "UT", "UV" };
    if (longForm.count(vr))
    {
      uint16_t reserved = 0;
      if (!this->U16(reserved, big) || !this->U32(length, big))
      {
        return false;
      }
    }
    else
    {
      uint16_t shortLength = 0;
      if (!this->U16(shortLength, big))
      {
        return false;
      }
      length = shortLength;
    }
    undefined = length == 0xFFFFFFFFu;
    return true;
  }

  // Elements up to @a end, or up to an item delimiter when @a inItem (undefined length).
  bool DataSet(uint64_t end, bool implicit, bool big, int depth, bool inItem)
  {
    if (depth > 32)
    {
      return this->Fail("damaged: sequences nested too deep");
    }
    while (this->Position < end)
    {
      uint16_t group = 0, element = 0;
      if (!this->U16(group, big) || !this->U16(element, big))
      {
        return this->Short();
      }
      if (group == 0xFFFE && element == 0xE00D) // item delimitation
      {
        uint32_t zero = 0;
        if (!this->U32(zero, big))
        {
          return this->Short();
        }
        return inItem ? true : this->Fail("damaged: an item delimiter outside an item");
      }
      if (depth == 0)
      {
        this->SawRows = this->SawRows || (group == 0x0028 && element == 0x0010);
        this->SawPixels = this->SawPixels || (group == 0x7FE0 && element == 0x0010);
      }
      uint32_t length = 0;
      bool undefined = false;
      std::string vr;
      if (implicit || group == 0xFFFE)
      {
        if (!this->U32(length, big))
        {
          return this->Short();
        }
        undefined = length == 0xFFFFFFFFu;
        vr = undefined ? "SQ" : "";
      }
      else if (!this->ExplicitHeader(vr, length, undefined, big))
      {
        return this->Short();
      }
      if (undefined)
      {
        const bool pixels = group == 0x7FE0 && element == 0x0010;
        if (!pixels && vr != "SQ" && vr != "UN")
        {
          return this->Fail("damaged: an undefined length on a " + vr + " element");
        }
        // UN with an undefined length is an implicit-VR sequence.
        if (!this->Sequence(implicit || vr == "UN", big, depth + 1, pixels))
        {
          return false;
        }
      }
      else if (!this->Skip(length))
      {
        return this->Short();
      }
    }
    if (inItem)
    {
      return this->Short(); // the item's delimiter never came
    }
    return this->Position == end || depth == 0 ||
      this->Fail("damaged: an element runs past its container");
  }

  // Items of an undefined-length sequence (or encapsulated pixel fragments) up to the
  // sequence delimiter.
  bool Sequence(bool implicit, bool big, int depth, bool fragments)
  {
    bool seenItem = false; // fragments: the first item is the basic offset table
    for (;;)
    {
      uint16_t group = 0, element = 0;
      uint32_t length = 0;
      if (!this->U16(group, big) || !this->U16(element, big) || !this->U32(length, big))
      {
        return this->Short();
      }
      if (group == 0xFFFE && element == 0xE0DD)
      {
        return true;
      }
      if (group != 0xFFFE || element != 0xE000)
      {
        return this->Fail("damaged: a sequence holds something other than items");
      }
      if (length == 0xFFFFFFFFu)
      {
        if (fragments || !this->DataSet(this->Size, implicit, big, depth, true))
        {
          return fragments ? this->Fail("damaged: a pixel fragment of undefined length") : false;
        }
      }
      else if (fragments)
      {
        if (depth == 1 && seenItem)
        {
          this->Fragments.emplace_back(this->Position, length);
        }
        seenItem = true;
        if (!this->Skip(length))
        {
          return this->Short();
        }
      }
      else if (this->Position + length > this->Size ||
        !this->DataSet(this->Position + length, implicit, big, depth, false))
      {
        return this->Short();
      }
    }
  }
};

} // namespace

namespace
{
uint16_t BigEndian16(const unsigned char* p)
{
  return static_cast<uint16_t>(p[0] << 8 | p[1]);
}

uint32_t BigEndian32(const unsigned char* p)
{
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// The first fragment of an encapsulated frame against the image's header: a damaged or
// mismatched codestream makes GDCM's codecs assert or overrun, so it is checked first.
std::string CheckFrameHeader(
  const SliceHeader& h, const std::vector<unsigned char>& f, uint32_t fragmentLength)
{
  const std::string& ts = h.TransferSyntaxUID;
  const std::string where = "'" + h.FileName + "': ";
  if (ts == "1.2.840.10008.1.2.5") // RLE: a 64-byte header of segment offsets
  {
    if (f.size() < 64)
    {
      return where + "RLE fragment shorter than its 64-byte header";
    }
    const auto u32 = [&f](std::size_t i)
    {
      return uint32_t(f[i]) | uint32_t(f[i + 1]) << 8 | uint32_t(f[i + 2]) << 16 |
        uint32_t(f[i + 3]) << 24;
    };
    const uint32_t segments = u32(0);
    if (segments != static_cast<uint32_t>(h.BitsAllocated / 8))
    {
      return where + "the RLE header names " + std::to_string(segments) + " segments, " +
        std::to_string(h.BitsAllocated / 8) + " expected for " + std::to_string(h.BitsAllocated) +
        "-bit pixels";
    }
    uint32_t previous = 64;
    for (uint32_t k = 0; k < segments; ++k)
    {
      const uint32_t offset = u32(4 + 4 * k);
      if (offset < previous || offset >= fragmentLength)
      {
        return where + "damaged RLE header (segment offsets)";
      }
      previous = offset;
    }
    return std::string();
  }
  const bool jpeg = ts.compare(0, 20, "1.2.840.10008.1.2.4.") == 0;
  if (!jpeg)
  {
    return std::string();
  }
  // JPEG 2000 codestream: SOC (FF4F) then SIZ (FF51).
  if (f.size() >= 2 && f[0] == 0xFF && f[1] == 0x4F)
  {
    if (f.size() < 42 || f[2] != 0xFF || f[3] != 0x51)
    {
      return where + "damaged JPEG 2000 codestream (no SIZ marker)";
    }
    const uint32_t width = BigEndian32(&f[8]) - BigEndian32(&f[16]);
    const uint32_t height = BigEndian32(&f[12]) - BigEndian32(&f[20]);
    const uint16_t components = BigEndian16(&f[40]);
    if (width != static_cast<uint32_t>(h.Columns) || height != static_cast<uint32_t>(h.Rows) ||
      components != 1)
    {
      return where + "the JPEG 2000 codestream is " + std::to_string(width) + " x " +
        std::to_string(height) + " x " + std::to_string(components) + ", the header says " +
        std::to_string(h.Columns) + " x " + std::to_string(h.Rows) + " x 1";
    }
    return std::string();
  }
  // JPEG and JPEG-LS: SOI (FFD8), then segments up to a start-of-frame marker.
  if (f.size() < 4 || f[0] != 0xFF || f[1] != 0xD8)
  {
    return where + "damaged JPEG stream (no start-of-image marker)";
  }
  std::size_t i = 2;
  while (i + 4 <= f.size())
  {
    if (f[i] != 0xFF)
    {
      return where + "damaged JPEG stream (a segment without a marker)";
    }
    const unsigned char marker = f[i + 1];
    if (marker == 0xFF)
    {
      ++i; // fill byte
      continue;
    }
    const uint16_t length = BigEndian16(&f[i + 2]);
    const bool frame =
      (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) ||
      marker == 0xF7; // SOFn, SOF55 (JPEG-LS)
    if (frame)
    {
      if (length < 8 || i + 2 + length > f.size())
      {
        return where + "damaged JPEG frame header";
      }
      const int precision = f[i + 4];
      const uint16_t height = BigEndian16(&f[i + 5]);
      const uint16_t width = BigEndian16(&f[i + 7]);
      const int components = f[i + 9];
      if (width != h.Columns || height != h.Rows || components != 1 ||
        precision > h.BitsAllocated || precision < 2)
      {
        return where + "the JPEG frame is " + std::to_string(width) + " x " +
          std::to_string(height) + " x " + std::to_string(components) + " at " +
          std::to_string(precision) + " bits, the header says " + std::to_string(h.Columns) +
          " x " + std::to_string(h.Rows) + " x 1 at " + std::to_string(h.BitsAllocated) + " bits";
      }
      return std::string();
    }
    if (length < 2)
    {
      return where + "damaged JPEG stream (a segment length below 2)";
    }
    i += 2 + length;
  }
  return where + "damaged JPEG stream (no frame header in the first fragment)";
}
} // namespace

bool LooksLikeDICOM(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char magic[132] = {};
  in.read(magic, sizeof(magic));
  return in.gcount() == 132 && std::memcmp(magic + 128, "DICM", 4) == 0;
}

std::string ReadSliceHeader(const std::string& path, SliceHeader& h)
{
  h = SliceHeader();
  h.FileName = path;
  std::string syntax;
  const std::string structure = StructureCheck(path).Run(syntax);
  if (!structure.empty())
  {
    return LooksLikeDICOM(path) ? "the DICOM file is " + structure
                                : "not a DICOM file (" + structure + ")";
  }
  CaptureGDCMMessages capture;
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  const gdcm::Tag pixelData(0x7fe0, 0x0010);
  if (!reader.ReadUpToTag(pixelData, std::set<gdcm::Tag>{ pixelData }))
  {
    if (LooksLikeDICOM(path))
    {
      const std::string why = capture.First();
      return "the DICOM header does not parse" +
        (why.empty() ? std::string() : " (GDCM: " + why + ")");
    }
    const std::string why = capture.First();
    return "not a DICOM file" + (why.empty() ? std::string() : " (GDCM: " + why + ")");
  }
  const gdcm::File& file = reader.GetFile();
  const gdcm::DataSet& ds = file.GetDataSet();
  gdcm::StringFilter filter;
  filter.SetFile(file);

  const char* ts = file.GetHeader().GetDataSetTransferSyntax().GetString();
  h.TransferSyntaxUID = ts ? ts : "";
  h.SOPClassUID = Text(filter, ds, gdcm::Tag(0x0008, 0x0016));
  h.Modality = Text(filter, ds, gdcm::Tag(0x0008, 0x0060));
  h.StudyInstanceUID = Text(filter, ds, gdcm::Tag(0x0020, 0x000d));
  h.SeriesInstanceUID = Text(filter, ds, gdcm::Tag(0x0020, 0x000e));
  h.FrameOfReferenceUID = Text(filter, ds, gdcm::Tag(0x0020, 0x0052));
  h.SeriesDescription = Text(filter, ds, gdcm::Tag(0x0008, 0x103e));
  h.PhotometricInterpretation = Text(filter, ds, gdcm::Tag(0x0028, 0x0004));
  h.GantryDetectorTilt = Text(filter, ds, gdcm::Tag(0x0018, 0x1120));
  h.InstanceNumber = Integer(Text(filter, ds, gdcm::Tag(0x0020, 0x0013)), 0);
  h.Rows = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0010)), 0);
  h.Columns = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0011)), 0);
  h.SamplesPerPixel = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0002)), 1);
  h.NumberOfFrames = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0008)), 1);
  h.BitsAllocated = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0100)), 0);
  h.BitsStored = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0101)), 0);
  h.HighBit = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0102)), -1);
  h.PixelRepresentation = Integer(Text(filter, ds, gdcm::Tag(0x0028, 0x0103)), -1);
  h.HasPosition = Numbers(Text(filter, ds, gdcm::Tag(0x0020, 0x0032)), h.Position, 3);
  h.HasOrientation = Numbers(Text(filter, ds, gdcm::Tag(0x0020, 0x0037)), h.Orientation, 6);
  h.HasPixelSpacing = Numbers(Text(filter, ds, gdcm::Tag(0x0028, 0x0030)), h.PixelSpacing, 2);
  const double thickness = ParseDecimalString(Text(filter, ds, gdcm::Tag(0x0018, 0x0050)));
  h.SliceThickness = std::isnan(thickness) ? 0.0 : thickness;
  const double slope = ParseDecimalString(Text(filter, ds, gdcm::Tag(0x0028, 0x1053)));
  const double intercept = ParseDecimalString(Text(filter, ds, gdcm::Tag(0x0028, 0x1052)));
  h.RescaleSlope = std::isnan(slope) ? 1.0 : slope;
  h.RescaleIntercept = std::isnan(intercept) ? 0.0 : intercept;
  ReadPETTags(filter, ds, h.PET);

  if (h.Rows <= 0 || h.Columns <= 0)
  {
    return "no Rows (0028,0010) / Columns (0028,0011): not an image";
  }
  // The image pixel module, checked before GDCM decodes with it (it asserts on nonsense).
  const std::string damaged = "the DICOM file is damaged or incomplete: ";
  if (h.BitsAllocated != 8 && h.BitsAllocated != 16 && h.BitsAllocated != 32 &&
    h.BitsAllocated != 64)
  {
    return damaged + "BitsAllocated (0028,0100) is " + std::to_string(h.BitsAllocated) +
      " (8, 16, 32 or 64 expected)";
  }
  if (h.BitsStored < 1 || h.BitsStored > h.BitsAllocated)
  {
    return damaged + "BitsStored (0028,0101) is " + std::to_string(h.BitsStored) + " for " +
      std::to_string(h.BitsAllocated) + " bits allocated";
  }
  if (h.HighBit < h.BitsStored - 1 || h.HighBit >= h.BitsAllocated)
  {
    return damaged + "HighBit (0028,0102) is " + std::to_string(h.HighBit);
  }
  if (h.PixelRepresentation != 0 && h.PixelRepresentation != 1)
  {
    return damaged + "PixelRepresentation (0028,0103) is " + std::to_string(h.PixelRepresentation);
  }
  if (h.Rows > 65535 || h.Columns > 65535)
  {
    return damaged + "Rows or Columns over 65535";
  }
  return std::string();
}

std::string ReadSlicePixels(const SliceHeader& h, float* out)
{
  std::string syntax;
  StructureCheck check(h.FileName);
  const std::string structure = check.Run(syntax);
  if (!structure.empty())
  {
    return "'" + h.FileName + "': the DICOM file is " + structure;
  }
  if (!check.Fragments.empty())
  {
    std::vector<unsigned char> first(std::min<uint32_t>(check.Fragments.front().second, 1u << 16));
    std::ifstream in(h.FileName, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(check.Fragments.front().first));
    in.read(reinterpret_cast<char*>(first.data()), static_cast<std::streamsize>(first.size()));
    const std::string frame = CheckFrameHeader(h, first, check.Fragments.front().second);
    if (!frame.empty())
    {
      return frame;
    }
  }
  else if (h.TransferSyntaxUID.compare(0, 20, "1.2.840.10008.1.2.4.") == 0 ||
    h.TransferSyntaxUID == "1.2.840.10008.1.2.5")
  {
    return "'" + h.FileName + "': transfer syntax " + h.TransferSyntaxUID +
      " needs encapsulated pixel data, which the file does not have";
  }
  CaptureGDCMMessages capture;
  gdcm::ImageReader reader;
  reader.SetFileName(h.FileName.c_str());
  const auto gdcmSays = [&capture]()
  {
    const std::string why = capture.First();
    return why.empty() ? std::string() : " (GDCM: " + why + ")";
  };
  if (!reader.Read())
  {
    return "cannot read the pixel data of '" + h.FileName +
      "': the file is truncated, damaged or its transfer syntax " + h.TransferSyntaxUID +
      " is not supported" + gdcmSays();
  }
  const gdcm::Image& image = reader.GetImage();
  const gdcm::PixelFormat& format = image.GetPixelFormat();
  if (format.GetSamplesPerPixel() != 1)
  {
    return "'" + h.FileName + "' has " + std::to_string(format.GetSamplesPerPixel()) +
      " samples per pixel: only grey-scale images are supported";
  }
  if (image.GetDimension(0) != static_cast<unsigned int>(h.Columns) ||
    image.GetDimension(1) != static_cast<unsigned int>(h.Rows))
  {
    return "'" + h.FileName + "': the pixel data does not match Rows x Columns";
  }
  const std::size_t count = static_cast<std::size_t>(h.Columns) * static_cast<std::size_t>(h.Rows);
  const gdcm::ByteValue* raw = image.GetDataElement().GetByteValue();
  if (raw && raw->GetLength() < count * format.GetPixelSize())
  {
    return "'" + h.FileName + "': its pixel data holds " + std::to_string(raw->GetLength()) +
      " bytes, " + std::to_string(count * format.GetPixelSize()) + " expected for " +
      std::to_string(h.Columns) + " x " + std::to_string(h.Rows) + " pixels";
  }
  std::vector<char> buffer(image.GetBufferLength());
  if (buffer.size() < count * format.GetPixelSize() || !image.GetBuffer(buffer.data()))
  {
    return "cannot decode the pixel data of '" + h.FileName + "' (transfer syntax " +
      h.TransferSyntaxUID + "): truncated or damaged" + gdcmSays();
  }
  const double a = h.RescaleSlope, b = h.RescaleIntercept;
  switch (format.GetScalarType())
  {
    case gdcm::PixelFormat::UINT8:
      Rescale<uint8_t>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::INT8:
      Rescale<int8_t>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::UINT12:
    case gdcm::PixelFormat::UINT16:
      Rescale<uint16_t>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::INT12:
    case gdcm::PixelFormat::INT16:
      Rescale<int16_t>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::UINT32:
      Rescale<uint32_t>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::INT32:
      Rescale<int32_t>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::FLOAT32:
      Rescale<float>(buffer.data(), count, a, b, out);
      break;
    case gdcm::PixelFormat::FLOAT64:
      Rescale<double>(buffer.data(), count, a, b, out);
      break;
    default:
      return "'" + h.FileName + "' has pixels of type " + format.GetScalarTypeAsString() +
        ", which is not supported";
  }
  return std::string();
}

SeriesGeometry ComputeSeriesGeometry(
  const std::vector<SliceHeader>& slices, double relativeGapTolerance)
{
  SeriesGeometry g;
  if (slices.empty())
  {
    g.Error = "no slices";
    return g;
  }
  const SliceHeader& first = slices.front();
  for (const SliceHeader& s : slices)
  {
    if (!s.HasPosition)
    {
      g.Error = "ImagePositionPatient (0020,0032) is missing in '" + s.FileName + "'";
      return g;
    }
    if (!s.HasOrientation)
    {
      g.Error = "ImageOrientationPatient (0020,0037) is missing in '" + s.FileName + "'";
      return g;
    }
    if (!s.HasPixelSpacing)
    {
      g.Error = "PixelSpacing (0028,0030) is missing in '" + s.FileName + "'";
      return g;
    }
    if (s.Rows != first.Rows || s.Columns != first.Columns)
    {
      g.Error = "slices differ in size: '" + s.FileName + "' is " + std::to_string(s.Columns) +
        " x " + std::to_string(s.Rows) + ", '" + first.FileName + "' " +
        std::to_string(first.Columns) + " x " + std::to_string(first.Rows);
      return g;
    }
    for (int a = 0; a < 6; ++a)
    {
      if (std::abs(s.Orientation[a] - first.Orientation[a]) > 1e-4)
      {
        g.Error = "slices differ in ImageOrientationPatient: '" + s.FileName + "' and '" +
          first.FileName + "'";
        return g;
      }
    }
    for (int a = 0; a < 2; ++a)
    {
      if (std::abs(s.PixelSpacing[a] - first.PixelSpacing[a]) > 1e-4 * first.PixelSpacing[a])
      {
        g.Error =
          "slices differ in PixelSpacing: '" + s.FileName + "' and '" + first.FileName + "'";
        return g;
      }
    }
  }
  if (!(first.PixelSpacing[0] > 0.0) || !(first.PixelSpacing[1] > 0.0))
  {
    g.Error = "PixelSpacing (0028,0030) is not positive in '" + first.FileName + "'";
    return g;
  }

  // Axes: i along the row direction (columns increase), j along the column direction, k the
  // normal r x c.
  double r[3] = { first.Orientation[0], first.Orientation[1], first.Orientation[2] };
  double c[3] = { first.Orientation[3], first.Orientation[4], first.Orientation[5] };
  const double nr = std::sqrt(Dot(r, r)), nc = std::sqrt(Dot(c, c));
  if (std::abs(nr - 1.0) > 1e-3 || std::abs(nc - 1.0) > 1e-3 || std::abs(Dot(r, c)) > 1e-3)
  {
    g.Error = "ImageOrientationPatient (0020,0037) of '" + first.FileName +
      "' is not two orthogonal unit vectors";
    return g;
  }
  for (int a = 0; a < 3; ++a)
  {
    r[a] /= nr;
    c[a] /= nc;
  }
  const double n[3] = { r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2],
    r[0] * c[1] - r[1] * c[0] };

  const std::size_t count = slices.size();
  std::vector<double> s(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    s[i] = Dot(n, slices[i].Position);
  }
  g.Order.resize(count);
  std::iota(g.Order.begin(), g.Order.end(), std::size_t(0));
  std::stable_sort(
    g.Order.begin(), g.Order.end(), [&s](std::size_t a, std::size_t b) { return s[a] < s[b]; });
  g.Positions.resize(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    g.Positions[k] = s[g.Order[k]];
  }

  const SliceHeader& base = slices[g.Order[0]];
  const double pixel = std::min(first.PixelSpacing[0], first.PixelSpacing[1]);
  for (std::size_t k = 1; k < count; ++k)
  {
    const SliceHeader& slice = slices[g.Order[k]];
    double d[3];
    for (int a = 0; a < 3; ++a)
    {
      d[a] = slice.Position[a] - base.Position[a];
    }
    const double along = Dot(d, n);
    double side = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      side += (d[a] - along * n[a]) * (d[a] - along * n[a]);
    }
    side = std::sqrt(side);
    if (side > std::max(0.01, 0.05 * pixel))
    {
      g.Error = "slice positions are not along the slice normal: '" + slice.FileName + "' is " +
        std::to_string(side) + " mm off the normal through the first slice (gantry tilt? " +
        "GantryDetectorTilt (0018,1120) = '" + slice.GantryDetectorTilt +
        "'); tilted or sheared series are not supported";
      return g;
    }
  }

  for (int a = 0; a < 3; ++a)
  {
    g.Origin[a] = base.Position[a];
    g.Direction[3 * a + 0] = r[a];
    g.Direction[3 * a + 1] = c[a];
    g.Direction[3 * a + 2] = n[a];
  }
  g.Dimensions[0] = first.Columns;
  g.Dimensions[1] = first.Rows;
  g.Dimensions[2] = static_cast<int>(count);
  g.Spacing[0] = first.PixelSpacing[1]; // between columns
  g.Spacing[1] = first.PixelSpacing[0]; // between rows

  if (count == 1)
  {
    g.Spacing[2] = first.SliceThickness > 0.0 ? first.SliceThickness : 1.0;
    g.Warning = "a single slice: its thickness (" + std::to_string(g.Spacing[2]) +
      " mm) is used as the slice spacing";
    return g;
  }

  std::vector<double> gaps(count - 1);
  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    gaps[k] = g.Positions[k + 1] - g.Positions[k];
  }
  std::vector<double> sorted = gaps;
  std::sort(sorted.begin(), sorted.end());
  g.GapMin = sorted.front();
  g.GapMax = sorted.back();
  g.GapMedian = sorted[sorted.size() / 2];
  g.GapMean = (g.Positions.back() - g.Positions.front()) / static_cast<double>(count - 1);

  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    if (gaps[k] <= 1e-3 * std::max(g.GapMedian, 1e-3))
    {
      g.Error = "two slices lie at the same position " + std::to_string(g.Positions[k]) +
        " mm along the normal ('" + slices[g.Order[k]].FileName + "' and '" +
        slices[g.Order[k + 1]].FileName +
        "'): a dynamic, multi-phase or duplicated series is not supported; select one series "
        "or one time frame";
      return g;
    }
  }
  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    if (gaps[k] > 1.5 * g.GapMedian)
    {
      const long missing = std::lround(gaps[k] / g.GapMedian) - 1;
      g.Error = "missing slices: a gap of " + std::to_string(gaps[k]) + " mm between '" +
        slices[g.Order[k]].FileName + "' and '" + slices[g.Order[k + 1]].FileName +
        "' (the median gap is " + std::to_string(g.GapMedian) + " mm; about " +
        std::to_string(std::max(missing, 1L)) + " slice(s) missing)";
      return g;
    }
  }

  g.Spacing[2] = g.GapMean;
  for (std::size_t k = 0; k < count; ++k)
  {
    const double uniform = g.Positions.front() + static_cast<double>(k) * g.GapMean;
    g.MaxPositionDeviation = std::max(g.MaxPositionDeviation, std::abs(g.Positions[k] - uniform));
  }
  if (g.GapMax - g.GapMin > relativeGapTolerance * g.GapMean)
  {
    std::ostringstream w;
    w << "uneven slice spacing: gaps between slice positions range from " << g.GapMin << " to "
      << g.GapMax << " mm; the volume uses the mean gap " << g.GapMean
      << " mm, so slices are placed up to " << g.MaxPositionDeviation
      << " mm from their recorded positions (field data SliceGapMin, SliceGapMax, "
         "SlicePositions)";
    g.Warning = w.str();
  }
  return g;
}

} // namespace dicom
} // namespace dualvis
