// Shared pieces of the SFAE benchmarks: the built-in face (neutral, cached), the frame every
// figure animates, the machine line printed beside the table, and small timing helpers.
#pragma once

#include "sfaeFapFrame.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace sfaebench
{

/// The built-in neutral face (vtkSFAEFaceSource with data/face.json), generated once.
vtkPolyData* builtInFace();

/// All 66 low-level FAPs (3..68) sent at `fraction` of the way from neutral to the top of their
/// typical range (sfae::fap(n).maxValue; for a FAP whose range only goes negative, towards
/// minValue). The benchmarks use 0.5 ("mid-range") and alternate it with a neighbouring value
/// so every frame really changes the face.
sfae::FapFrame allFapsFrame(double fraction);

/// "cores, CPU model" of this machine, e.g. "2 cores, AMD EPYC 7B13".
std::string machineLine();

/// Median of the values (the vector is reordered).
double median(std::vector<double> values);

/// Sets the number of threads vtkSMPTools may use (TBB backend) and returns the number it
/// reports it will use.
int useThreads(int n);

} // namespace sfaebench
