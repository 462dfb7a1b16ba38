// The FAP deformation of the face (paper "Greta: A Simple Facial Animation Engine", §4-5):
// every translational FAP moves the skin inside an ellipsoidal area of influence centred on its
// feature point by  dx = W(d) * W'k * FAP * FAPU * direction  (eq. 3), with W a smooth
// fall-off of the normalised ellipsoidal distance d (WeightFunction) and W'k a per-FAP weight
// of each specific area (data/influence.json); the jaw, eyeballs, pupils and tongue roll move
// as blended rigid parts (data/rigid.json); FAP 1 and 2 are expanded from data/visemes.json
// and data/expressions.json (rule in sfaeHighLevelFaps.h: low-level FAPs defined in the frame,
// i.e. sent, held or filled in by the decoder, override the high-level contribution of the same
// FAP). Step order: sfaeRigModel.h.
//
// Input: the face model contract (FeaturePoint, SpecificArea(+Names), Part(+Names) point
// arrays; FeaturePointCodes/Positions, FAPU, EyeballCenters, EyeballRadius field data).
// Output: the deformed points; every input array passed through (the Normals array is the
// NEUTRAL one: vtkSFAEPointNormals recomputes it downstream, and the furrow filter reads the
// neutral normals on purpose); point array "Displacement" (float3) = the eq.-3 part only,
// before the jaw/eye/tongue motions; field "FAPValues" (double, 68 tuples, index n-1; 0 for
// FAPs 1 and 2) = the effective values after FAP 1/2 blending, read by every filter
// downstream; field "FeaturePointPositions" replaced by the moved positions.
//
// The four calibration files are read again when a file name changes, when a file's
// modification time on disk changes, or after ReloadCalibration() (the rule of every filter that
// reads calibration, sfaeCalibrationSlot.h). The per-model work (who is influenced, by how much)
// is done once and redone only when the input model (pointer or MTime), the calibration or the
// weight function changes. Editing a file on disk does not Modified() the filter: call
// Modified() (or change a FAP) to make the pipeline re-execute. A failed update (a bad file, a
// model the rig cannot use) reports why, leaves the output empty and returns 0.
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include "sfaeFapFrame.h"

#include <memory>
#include <vector>

class SFAEFILTERS_EXPORT vtkSFAEFapDeformFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSFAEFapDeformFilter* New();
  vtkTypeMacro(vtkSFAEFapDeformFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WeightFunctions
  {
    RaisedCosine = 0, ///< 0.5 (1 + cos(pi d)), the paper's (default)
    SmoothStep = 1,   ///< 1 - (3 d^2 - 2 d^3)
    Wendland = 2      ///< (1 - d)^4 (4 d + 1)
  };
  vtkSetClampMacro(WeightFunction, int, RaisedCosine, Wendland);
  vtkGetMacro(WeightFunction, int);

  /// The anatomical limits of influence.json (on by default): values past what the face can
  /// do saturate smoothly. Off: every value is used as sent (to measure the limits).
  vtkSetMacro(ApplyLimits, vtkTypeBool);
  vtkGetMacro(ApplyLimits, vtkTypeBool);
  vtkBooleanMacro(ApplyLimits, vtkTypeBool);
  /// The lip contact rule of rigid.json (on by default): lips that would pass through each
  /// other meet. Off for measuring one FAP's own field (the glTF morph targets).
  vtkSetMacro(LipContact, vtkTypeBool);
  vtkGetMacro(LipContact, vtkTypeBool);
  vtkBooleanMacro(LipContact, vtkTypeBool);
  /// The largest value of FAP n (sign > 0: positive, else negative, as a magnitude) the filter
  /// applies linearly (plain eq. 3, below its limit's knee); updates the filter's model first.
  double GetLinearRange(int n, int sign);
  /// The value FAP n was applied with in the last update: for the eq.-3 FAPs the amplitude of
  /// its area of influence after the lip contact rule and the overlap solve (so a linear sum of
  /// per-FAP fields, a glTF morph, reproduces the frame), else its effective value.
  double GetAppliedAmplitude(int n) const;

  /// data/influence.json by default (empty = sfae::dataFile("influence.json")).
  vtkSetStringMacro(CalibrationFile);
  vtkGetStringMacro(CalibrationFile);
  /// data/rigid.json by default.
  vtkSetStringMacro(RigidFile);
  vtkGetStringMacro(RigidFile);
  vtkSetStringMacro(VisemeFile);
  vtkGetStringMacro(VisemeFile);
  vtkSetStringMacro(ExpressionFile);
  vtkGetStringMacro(ExpressionFile);
  /// Reads the four files again on the next update, even if they look unchanged.
  void ReloadCalibration();

  /// Low-level FAP n (3..68), marked as sent (and so defined) in the frame. Modified() only on
  /// change.
  void SetFap(int n, double value);
  /// The value set for FAP n (not the effective one; see GetEffectiveFap).
  double GetFap(int n) const;
  /// FAP 1: viseme select1, select2 (0..14), blend (0..63, weight of select1). Marks FAP 1 sent.
  void SetViseme(int select1, int select2, int blend);
  /// FAP 2: expressions select1/2 (0..6) with their intensities (0..63). Marks FAP 2 sent.
  void SetExpression(int select1, int intensity1, int select2, int intensity2);
  /// A whole decoded frame (values, mask, defined, FAP 1/2 records). The face shows what the
  /// frame defines (FapFrame::defined), which is what the decoding options say.
  void SetFrame(const sfae::FapFrame& frame);
  const sfae::FapFrame& GetFrame() const { return this->Frame; }
  /// Everything back to neutral: no FAP sent or defined.
  void ResetFaps();
  /// Effective value of FAP n after the last update (after FAP 1/2 blending).
  double GetEffectiveFap(int n) const;

  /// The area of influence of one FAP (valid after an update): the mesh points it moves with
  /// their weights W(d) * W'k (1 at the FP) and the ellipsoid. nullptr for the FAPs without
  /// an ellipsoid (jaw, eyeballs, tongue roll, head) or before the first update.
  struct Influence
  {
    int Fap = 0;
    std::vector<vtkIdType> PointIds;
    std::vector<float> Weights;
    double Centre[3] = {0, 0, 0};
    double Radii[3] = {0, 0, 0};                           ///< cm
    double Axes[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; ///< Axes[i] = direction of Radii[i]
  };
  const Influence* GetInfluence(int fap);
  /// How much each point follows the jaw (0..1), after an update; empty before.
  std::vector<float> GetJawWeights() const;
  /// The jaw angle (rad, about the hinge) the current open_jaw value produces.
  double GetJawAngle() const { return this->JawAngle; }

protected:
  vtkSFAEFapDeformFilter();
  ~vtkSFAEFapDeformFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int WeightFunction = RaisedCosine;
  vtkTypeBool ApplyLimits = 1;
  vtkTypeBool LipContact = 1;
  char* CalibrationFile = nullptr;
  char* RigidFile = nullptr;
  char* VisemeFile = nullptr;
  char* ExpressionFile = nullptr;
  sfae::FapFrame Frame;
  double JawAngle = 0;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;

  vtkSFAEFapDeformFilter(const vtkSFAEFapDeformFilter&) = delete;
  void operator=(const vtkSFAEFapDeformFilter&) = delete;
};
