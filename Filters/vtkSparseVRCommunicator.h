// sparsevr::Communicator over a vtkMultiProcessController: the kernels' collectives run on the
// ranks of ParaView's MPI (pvbatch, pvserver). A failed transfer throws std::runtime_error.
// Not wrapped: the adapters use it, users do not.
#ifndef vtkSparseVRCommunicator_h
#define vtkSparseVRCommunicator_h

#include "common/Communicator.h"

class vtkMultiProcessController;

class vtkSparseVRCommunicator final : public sparsevr::Communicator
{
public:
  explicit vtkSparseVRCommunicator(vtkMultiProcessController* controller);

  int rank() const override;
  int size() const override;
  std::vector<std::string> allGather(const std::string& bytes) override;
  std::vector<std::string> gather(const std::string& bytes, int root) override;
  void broadcast(std::string& bytes, int root) override;
  void send(const void* data, std::size_t bytes, int destination, int tag) override;
  void receive(void* data, std::size_t bytes, int source, int tag) override;

private:
  vtkMultiProcessController* Controller;
};

#endif
