// The MPEG-4 FAP table (sfaeMpeg4Tables.h) for scripts: static look-ups only, so Python code asks
// SFAE's tables instead of repeating numbers (names, units, directions, typical ranges).
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkObject.h"

class vtkPolyData;

class SFAEFILTERS_EXPORT vtkSFAEFapTable : public vtkObject
{
public:
  static vtkSFAEFapTable* New();
  vtkTypeMacro(vtkSFAEFapTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// sfae::FapKind as numbers.
  enum FapKinds
  {
    HighLevel = 0,
    Translation = 1,
    Rotation = 2,
    Dilation = 3,
    TongueRoll = 4
  };

  /// Number of FAPs (68).
  static int GetNumberOfFaps();
  /// "open_jaw" for 3; "" outside 1..68.
  static const char* GetFapName(int fap);
  /// 3 for "open_jaw"; 0 for an unknown name.
  static int GetFapNumber(const char* name);
  /// FapKinds value; -1 outside 1..68.
  static int GetFapKind(int fap);
  /// "IRISD", "ES", "ENS", "MNS", "MW", "AU" or "" (FAPs 1, 2; outside 1..68).
  static const char* GetFapUnitName(int fap);
  /// Unit direction of the positive motion (the rotation axis for rotations); 0 vector outside.
  static void GetFapDirection(int fap, double direction[3]);
  /// Code (group * 100 + index) of the feature point it moves; 0 for FAPs 1, 2 and outside.
  static int GetFapFeaturePoint(int fap);
  static bool IsFapBidirectional(int fap);
  /// Typical value range (the slider's ends).
  static double GetFapMinValue(int fap);
  static double GetFapMaxValue(int fap);
  /// Size of one unit of the FAP on `model` (cm, from its FAPU field; rad for AU). 0 when the
  /// model has no valid FAPU field or the FAP has no unit.
  static double GetFapUnitSize(vtkPolyData* model, int fap);
  /// "2.10" for 210.
  static const char* GetFeaturePointName(int code);

protected:
  vtkSFAEFapTable() = default;
  ~vtkSFAEFapTable() override = default;

private:
  vtkSFAEFapTable(const vtkSFAEFapTable&) = delete;
  void operator=(const vtkSFAEFapTable&) = delete;
};
