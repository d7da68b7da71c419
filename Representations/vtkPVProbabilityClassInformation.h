/**
 * @class   vtkPVProbabilityClassInformation
 * @brief   The classes a Probabilistic Volume representation found in its data, for the client.
 *
 * Gathered from the data server's vtkProbabilisticVolumeRepresentation (root only): per class
 * in label order, the probability array's name, the class name and the default transfer
 * function of the paper (colour, max opacity). The data itself stays on the server; this is what
 * the client needs to create one lookup table per class.
 */

#ifndef vtkPVProbabilityClassInformation_h
#define vtkPVProbabilityClassInformation_h

#include "SparseVRRepresentationsModule.h"
#include "vtkPVInformation.h"

#include <string>
#include <vector>

class SPARSEVRREPRESENTATIONS_EXPORT vtkPVProbabilityClassInformation : public vtkPVInformation
{
public:
  static vtkPVProbabilityClassInformation* New();
  vtkTypeMacro(vtkPVProbabilityClassInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void CopyFromObject(vtkObject* object) override;
  void AddInformation(vtkPVInformation* other) override;
  void CopyToStream(vtkClientServerStream* stream) override;
  void CopyFromStream(const vtkClientServerStream* stream) override;

  int GetNumberOfClasses() const { return static_cast<int>(this->Values.size() / 6); }
  const char* GetArrayName(int c) const { return this->Values[6 * c].c_str(); }
  const char* GetLabelName(int c) const { return this->Values[6 * c + 1].c_str(); }
  /// component 0..2: default red, green, blue; 3: default max opacity (0 for a background class)
  double GetDefault(int c, int component) const;

#if !defined(__VTK_WRAP__)
  /// 6 strings per class: array name, class name, red, green, blue, max opacity.
  const std::vector<std::string>& GetValues() const { return this->Values; }
#endif

protected:
  vtkPVProbabilityClassInformation();
  ~vtkPVProbabilityClassInformation() override;

private:
  vtkPVProbabilityClassInformation(const vtkPVProbabilityClassInformation&) = delete;
  void operator=(const vtkPVProbabilityClassInformation&) = delete;

  std::vector<std::string> Values;
};

#endif
