/**
 * @class   pqSparseVRClassColors
 * @brief   One colour per class, shared by the seeds overlay and the Probabilistic Volume.
 *
 * The Seed Editor's ClassNames and ClassColors are the truth. From them this sets the
 * categorical lookup table that shows a seed volume over a slice (class colours, 0 transparent)
 * and the constant colour of each class's Probability_<name> lookup table, which the
 * Probabilistic Volume composes and the Color Map Editor edits. Classes without a colour get
 * the Probabilistic Volume's default one (Representations/Kernels/compositor/ClassDefaults.h).
 */

#ifndef pqSparseVRClassColors_h
#define pqSparseVRClassColors_h

#include <QColor>
#include <QList>
#include <QString>
#include <QStringList>

#include <vector>

class pqPipelineSource;
class pqServer;
class vtkSMProxy;
class vtkSMSessionProxyManager;

class pqSparseVRClassColors
{
public:
  /// The Forest Classifier's most probable class per voxel, 1..L
  /// (vtkSparseVRDataUtilities::LabelArrayName), which the prediction overlay shows.
  static constexpr const char* PredictedClassArray = "Label";

  /// The classes of a Seed Editor proxy: its ClassNames, and ClassColors completed with defaults.
  static QStringList names(vtkSMProxy* editor);
  static QList<QColor> colors(vtkSMProxy* editor);

  /// The Probabilistic Volume's default colour of class `index` (0-based) among `names`, but
  /// cyan for a background class (grey there, where it is transparent): seeds and overlay of
  /// the background must show on a grey slice.
  static QColor defaultColor(const QStringList& names, int index);

  /// ClassColors property values (3 per class) for these colours.
  static std::vector<double> colorValues(const QList<QColor>& colors);

  /// The Forest Classifier's probability array of each class, in class order
  /// (sparsevr::classArrayNames: the rule the forest and the Probabilistic Volume follow).
  static QStringList probabilityArrayNames(const QStringList& classNames);

  /// Colours `display` (a representation of a seed volume) by its Seeds array through the
  /// categorical "Seeds" lookup table: each class its colour, 0 (not labeled) transparent.
  static void showSeedsAsOverlay(vtkSMProxy* display, const QStringList& names, const QList<QColor>& colors);

  /// The lookup table of a class-label array alone (ParaView shares it among all displays
  /// coloured by an array of that name: "Seeds", the forest's "Label"): categorical, the
  /// classes' colours, 0 (not labeled) transparent.
  static void configureClassLookupTable(
    vtkSMSessionProxyManager* pxm, const char* array, const QStringList& names, const QList<QColor>& colors);

  /// Classes renamed from `before` to `after` (the whole lists): the displays of `forest` that
  /// choose or colour by a probability array that changed (Probabilistic Volume's
  /// ProbabilityArrays, ColorArrayName) follow, so that they do not ask for an array the forest
  /// no longer makes nor take another class's.
  static void renameProbabilityArrays(pqPipelineSource* forest, const QStringList& before, const QStringList& after);

  /// Sets the constant colour of every class's Probability_<name> lookup table that exists
  /// (the Probabilistic Volume creates them, with its opacity defaults, when it first shows the
  /// class; the forest passes ClassColors on, so those defaults are these colours already).
  static void applyToProbabilityTables(pqServer* server, const QStringList& names, const QList<QColor>& colors);

  /**
   * Each class shown or hidden (the class list's check box) and its opacity in [0, 1] (as
   * Slicer's segment list): the prediction overlay's Label lookup table takes them as its
   * per-class opacities (0 when hidden); every Probabilistic Volume of `forests` leaves a hidden
   * class out of its Probability Arrays (no colour, no opacity) and the class's opacity curve
   * becomes its default ramp scaled by the opacity (opacity x default maximum x p).
   */
  static void applyClassVisibility(pqServer* server, const QList<pqPipelineSource*>& forests,
    const QStringList& names, const QList<bool>& shown, const QList<double>& opacities);
};

#endif
