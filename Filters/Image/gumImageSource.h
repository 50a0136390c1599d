// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumImageSource
 * @brief Synthetic volumes with the character of the thesis's uniform-grid examples (thesis
 * §5.2.2): noisy blobs, a branching vessel tree with thin tubes (CTA-like), a three-material
 * block with noise (engine-like); reproducible from a seed.
 *
 * Output: a vtkImageData of Dimensions points (each 1 to 1024; 2D when one is 1), spacing 1,
 * origin 0, point scalars "Intensity" in [0, 255] as unsigned char (default), unsigned short
 * (scaled by 257) or float. The same (type, dimensions, seed) always gives the same volume,
 * whatever the number of threads.
 * @sa gum::GenerateImage, gumTopologyGuidedDownsampling
 */
#ifndef gumImageSource_h
#define gumImageSource_h

#include "gumFiltersImageModule.h"

#include <vtkImageAlgorithm.h>

class GUMFILTERSIMAGE_EXPORT gumImageSource : public vtkImageAlgorithm
{
public:
  static gumImageSource* New();
  vtkTypeMacro(gumImageSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ImageTypes
  {
    NOISY_BLOBS = 0,
    VESSEL_TREE = 1,
    THREE_MATERIAL = 2
  };
  enum ScalarTypes
  {
    UNSIGNED_CHAR = 0,
    UNSIGNED_SHORT = 1,
    FLOAT = 2
  };

  ///@{
  /// Which volume (default VESSEL_TREE).
  vtkSetClampMacro(ImageType, int, NOISY_BLOBS, THREE_MATERIAL);
  vtkGetMacro(ImageType, int);
  ///@}

  ///@{
  /// Number of points per axis, each in [1, 1024] (default 64 64 64).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Seed of the layout and the noise (default 1).
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /// Scalar type of the output (default UNSIGNED_CHAR).
  vtkSetClampMacro(OutputScalarType, int, UNSIGNED_CHAR, FLOAT);
  vtkGetMacro(OutputScalarType, int);
  ///@}

protected:
  gumImageSource();
  ~gumImageSource() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumImageSource(const gumImageSource&) = delete;
  void operator=(const gumImageSource&) = delete;

  int ImageType = VESSEL_TREE;
  int Dimensions[3] = { 64, 64, 64 };
  unsigned int Seed = 1;
  int OutputScalarType = UNSIGNED_CHAR;
};

#endif
