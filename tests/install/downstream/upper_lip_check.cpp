// Builds the face with the installed filters and checks the standard's promise on one FAP:
// lower_t_midlip 200 moves feature point 2.2 (the upper lip's middle) down by 200 MNS units.
#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstdio>
#include <string>

int main()
{
  std::printf("SFAE data folder of the installed tree: %s\n", SFAE_INSTALLED_DATA_DIR);
  vtkNew<vtkSFAEFaceSource> face;
  vtkNew<vtkSFAEFapDeformFilter> deform;
  deform->SetInputConnection(face->GetOutputPort());
  deform->ApplyLimitsOff();
  deform->LipContactOff();
  const int fap = 4; // lower_t_midlip, FP 2.2, MNS, down for positive values
  deform->SetFap(fap, 200);
  deform->Update();
  vtkPolyData* neutral = face->GetOutput();
  vtkPolyData* posed = deform->GetOutput();
  vtkDataArray* codes = neutral->GetPointData()->GetArray("FeaturePoint");
  vtkDataArray* fapu = neutral->GetFieldData()->GetArray("FAPU");
  if (!codes || !fapu || posed->GetNumberOfPoints() != neutral->GetNumberOfPoints())
  {
    std::fprintf(stderr, "the face lacks its FeaturePoint or FAPU arrays\n");
    return 1;
  }
  const sfae::FapInfo& info = sfae::fap(fap);
  const int code = info.featurePoint;
  const double mns = fapu->GetComponent(0, 3) / 1024.0; // IRISD ES ENS MNS MW
  for (vtkIdType i = 0; i < neutral->GetNumberOfPoints(); ++i)
  {
    if (static_cast<int>(codes->GetComponent(i, 0)) != code) continue;
    double a[3], b[3];
    neutral->GetPoint(i, a);
    posed->GetPoint(i, b);
    const double expected = 200 * mns * info.direction.y, got = b[1] - a[1];
    std::printf("%.*s 200: FP %s moved %.6f cm along y, expected %.6f\n",
                static_cast<int>(info.name.size()), info.name.data(),
                sfae::featurePointName(code).c_str(), got, expected);
    return std::fabs(got - expected) < 1e-4 * std::fabs(expected) ? 0 : 1;
  }
  std::fprintf(stderr, "no vertex carries feature point %s\n",
               sfae::featurePointName(code).c_str());
  return 1;
}
