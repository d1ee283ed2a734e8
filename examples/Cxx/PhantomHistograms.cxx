// The main job on the built-in default: the PET-CT phantom's dual visibility histograms from
// the CPU reference, written as a composited image (PNG), a table (CSV) and a chart (PNG).
//
//   PhantomHistograms [output-folder] [image-size]
#include "vtkDualVisibilityHistogramFilter.h"
#include "vtkPETCTPhantomSource.h"

#include <vtkAxis.h>
#include <vtkCamera.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDelimitedTextWriter.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVector.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/stat.h>

namespace
{

// Soft tissue faint, bone bright, lungs and air transparent.
vtkNew<vtkVolumeProperty> CTProperty()
{
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000, 0.0);
  opacity->AddPoint(-200, 0.0);
  opacity->AddPoint(0, 0.015);
  opacity->AddPoint(100, 0.03);
  opacity->AddPoint(300, 0.08);
  opacity->AddPoint(1500, 0.5);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000, 0.0, 0.0, 0.0);
  color->AddRGBPoint(-100, 0.55, 0.35, 0.25);
  color->AddRGBPoint(100, 0.85, 0.6, 0.5);
  color->AddRGBPoint(400, 0.95, 0.9, 0.8);
  color->AddRGBPoint(1500, 1.0, 1.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(4.0);
  property->SetInterpolationTypeToLinear();
  return property;
}

// PET: uptake above the background shows, hot lesions opaque, in a "hot metal" ramp.
vtkNew<vtkVolumeProperty> PETProperty()
{
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(2.0, 0.0);
  opacity->AddPoint(4.0, 0.2);
  opacity->AddPoint(10.0, 0.8);
  opacity->AddPoint(25.0, 1.0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.0, 0.0);
  color->AddRGBPoint(3.0, 0.9, 0.1, 0.0);
  color->AddRGBPoint(8.0, 1.0, 0.7, 0.0);
  color->AddRGBPoint(20.0, 1.0, 1.0, 0.8);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(4.0);
  property->SetInterpolationTypeToLinear();
  return property;
}

void WriteImage(vtkImageData* composited, const std::string& path)
{
  auto* rgba = vtkFloatArray::SafeDownCast(composited->GetPointData()->GetArray("RGBA"));
  vtkNew<vtkImageData> image;
  image->SetDimensions(composited->GetDimensions());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(rgba->GetNumberOfTuples());
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c) // premultiplied colour over a black background
    {
      const double v = std::min(std::max(rgba->GetComponent(i, c), 0.0), 1.0);
      rgb->SetComponent(i, c, 255.0 * v);
    }
  }
  image->GetPointData()->SetScalars(rgb);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}

void AddHistogramChart(vtkChartXY* chart, vtkTable* table, const std::string& modality,
  const std::string& units, const unsigned char color[3])
{
  chart->SetTitle((modality + " visibility histogram").c_str());
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(
    table, (modality + " value").c_str(), (modality + " visibility fraction").c_str());
  line->SetColor(color[0], color[1], color[2], 255);
  line->SetWidth(2.0);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle((modality + " (" + units + ")").c_str());
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("visibility fraction");
}

void WriteChart(vtkTable* table, const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetSize(1200, 500);
  view->GetRenderWindow()->SetOffScreenRendering(true);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(2, 1));
  view->GetScene()->AddItem(matrix);
  const unsigned char gray[3] = { 60, 60, 60 }, orange[3] = { 230, 100, 0 };
  AddHistogramChart(
    vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, 0))), table, "CT", "HU", gray);
  AddHistogramChart(
    vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(1, 0))), table, "PET", "SUV", orange);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string folder = argc > 1 ? argv[1] : "out";
  const int size = argc > 2 ? std::atoi(argv[2]) : 384;
  mkdir(folder.c_str(), 0755);

  vtkNew<vtkPETCTPhantomSource> phantom;
  vtkNew<vtkDualVisibilityHistogramFilter> histograms;
  histograms->SetFirstVolumeConnection(phantom->GetOutputPort(0));
  histograms->SetSecondVolumeConnection(phantom->GetOutputPort(1));
  vtkNew<vtkVolumeProperty> ct = CTProperty();
  vtkNew<vtkVolumeProperty> pet = PETProperty();
  histograms->SetVolumeProperty(0, ct);
  histograms->SetVolumeProperty(1, pet);
  histograms->SetHistogramRange(1, 0.0, 25.0);
  histograms->SetNumberOfBins(128);
  histograms->SetSampleDistance(2.0);
  histograms->SetImageSize(size, size);

  // A frontal view of the whole body, as a radiologist's MIP would show it.
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(0, 0, 458);
  camera->SetPosition(0, -2000, 458);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(1500, 2500);
  histograms->SetCamera(camera);

  const auto start = std::chrono::steady_clock::now();
  histograms->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  WriteImage(histograms->GetImage(), folder + "/phantom_render.png");
  vtkNew<vtkDelimitedTextWriter> csv;
  csv->SetFileName((folder + "/phantom_histograms.csv").c_str());
  csv->SetInputData(histograms->GetHistogramTable());
  csv->Write();
  WriteChart(histograms->GetHistogramTable(), folder + "/phantom_histograms.png");

  std::cout << "PET-CT phantom, " << size << " x " << size << " rays, CPU reference: " << seconds
            << " s\n"
            << "  CT  total visibility " << histograms->GetTotalVisibility(0) << "\n"
            << "  PET total visibility " << histograms->GetTotalVisibility(1) << "\n"
            << "  sum of pixel alpha   " << histograms->GetTotalAlpha() << "\n"
            << "wrote " << folder << "/phantom_render.png, phantom_histograms.csv, "
            << "phantom_histograms.png\n";
  return 0;
}
