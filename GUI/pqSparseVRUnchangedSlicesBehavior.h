/**
 * @class   pqSparseVRUnchangedSlicesBehavior
 * @brief   An Orthographic Slice View re-slices only the displays whose data or slices changed.
 *
 * ParaView 5.11 re-slices every display of an Orthographic Slice View whenever the view updates
 * for any one of them: each slice representation (four per display: the 3D pane's and one per
 * 2D pane) marks itself modified in the view's update when its geometry filter is newer than
 * itself (the check meant for moved slice positions), and its own last execution made the
 * filter newer (vtkGeometryRepresentation::RequestData marks the filter modified on every run).
 * So a stroke, which changes only the panes' prediction subsets, re-sliced the whole grey volume
 * too: on ct-tooth (1.56 M voxels) four vtkThreeSliceFilter runs, each building a
 * vtkPointLocator over every voxel. In pvbatch (Testing/Benchmarks/OrthographicSliceReslicing.py,
 * ct-tooth and three subsets three voxel planes thick, load 4.5-5.2) a render after the subsets
 * changed took 2.17-2.33 s, 0.56-0.59 s with the slice representations marked current; in the
 * GUI the panes came 3.0-3.5 s after a stroke, 1.0-1.6 s with this behaviour
 * (PaintingLatencyOrthoCTTooth.xml, load 7-10).
 *
 * Before each render of an Orthographic Slice View (the view proxy's StartEvent, which comes
 * before its update) this behaviour marks every slice representation of the view as newer than
 * its geometry filter (vtkObject::Modified, which does not ask for an execution: a
 * representation executes only when marked for it, as its input's change or a property does).
 * A moved slice position still re-slices, as it modifies the filter later, in the view's
 * update. Built-in sessions only (it works on the client's VTK objects); in a client-server
 * session the server's representations keep ParaView's behaviour.
 */

#ifndef pqSparseVRUnchangedSlicesBehavior_h
#define pqSparseVRUnchangedSlicesBehavior_h

#include <QObject>

#include <memory>

class pqView;

class pqSparseVRUnchangedSlicesBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqSparseVRUnchangedSlicesBehavior(QObject* parent = nullptr);
  ~pqSparseVRUnchangedSlicesBehavior() override;

  void startup();
  void shutdown();

  /// Every slice representation of `view` (an Orthographic Slice View) is current: the view's
  /// next update re-slices only the displays marked for an execution or whose slices moved.
  static void markSlicesCurrent(pqView* view);

private:
  void watch(pqView* view);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
