#include "info_model.h"

#include "sfaeFapu.h"
#include "sfaeMpeg4Tables.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>

int printModelInfo(std::ostream& out, bool json, const sfae::app::ModelOption& face)
{
  vtkSmartPointer<vtkPolyData> model;
  try
  {
    model = face.neutralModel();
  }
  catch (const std::exception& e)
  {
    std::cerr << "sfae: error: " << e.what() << "\n";
    return 1;
  }
  vtkPointData* pd = model->GetPointData();
  vtkFieldData* fd = model->GetFieldData();
  auto* part = vtkIntArray::SafeDownCast(pd->GetArray("Part"));
  auto* area = vtkIntArray::SafeDownCast(pd->GetArray("SpecificArea"));
  auto* fp = vtkIntArray::SafeDownCast(pd->GetArray("FeaturePoint"));
  auto* partNames = vtkStringArray::SafeDownCast(fd->GetAbstractArray("PartNames"));
  auto* areaNames = vtkStringArray::SafeDownCast(fd->GetAbstractArray("SpecificAreaNames"));
  auto* codes = vtkIntArray::SafeDownCast(fd->GetArray("FeaturePointCodes"));
  vtkDataArray* fapu = fd->GetArray("FAPU");

  std::map<int, long> partCount, areaCount;
  std::set<int> onVertex;
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    ++partCount[part->GetValue(i)];
    ++areaCount[area->GetValue(i)];
    if (fp->GetValue(i) >= 0) onVertex.insert(fp->GetValue(i));
  }
  std::vector<std::string> positionOnly;
  for (vtkIdType i = 0; i < codes->GetNumberOfValues(); ++i)
    if (!onVertex.count(codes->GetValue(i)))
      positionOnly.push_back(sfae::featurePointName(codes->GetValue(i)));
  // The FAPU array holds the five distances in this order.
  std::string fapuNames[5];
  for (int k = 0; k < 5; ++k)
    fapuNames[k] = sfae::lengthUnitName(sfae::kNeutralDistances[k]);

  if (json)
  {
    nlohmann::ordered_json j;
    j["vertices"] = model->GetNumberOfPoints();
    j["triangles"] = model->GetNumberOfPolys();
    for (const auto& [p, c] : partCount)
      j["parts"][partNames->GetValue(p)] = c;
    for (const auto& [a, c] : areaCount)
      j["specific_areas"][areaNames->GetValue(a)] = c;
    j["feature_points"]["located"] = codes->GetNumberOfValues();
    j["feature_points"]["total"] = sfae::kNumFeaturePoints;
    j["feature_points"]["position_only"] = positionOnly;
    for (int k = 0; k < 5; ++k)
      j["fapu_cm"][fapuNames[k]] = fapu->GetTuple1(k);
    out << j.dump(2) << "\n";
    return 0;
  }
  out << "built-in face model\n";
  out << "  vertices:  " << model->GetNumberOfPoints() << "\n";
  out << "  triangles: " << model->GetNumberOfPolys() << "\n";
  out << "  parts (vertices):\n";
  for (const auto& [p, c] : partCount)
    out << "    " << std::left << std::setw(20) << partNames->GetValue(p) << c << "\n";
  out << "  specific areas (vertices):\n";
  for (const auto& [a, c] : areaCount)
    out << "    " << std::left << std::setw(20) << areaNames->GetValue(a) << c << "\n";
  out << "  feature points located: " << codes->GetNumberOfValues() << "/"
      << sfae::kNumFeaturePoints << " (position only:";
  for (const auto& n : positionOnly)
    out << " " << n;
  out << ")\n  FAPU (cm):";
  for (int k = 0; k < 5; ++k)
    out << " " << fapuNames[k] << "=" << std::setprecision(4) << fapu->GetTuple1(k);
  out << "\n";
  return 0;
}
