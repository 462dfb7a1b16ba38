#include "sfaeMeshIO.h"

#include "sfaeDiagnostics.h"
#include "sfaeMeshTransfer.h"
#include "sfaeModelCheck.h"
#include "sfaePlyHeader.h"
#include "sfaeVtkMessages.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sfae
{

std::string meshExtension(const std::string& path)
{
  return lowercaseExtension(path);
}

bool isWritableMeshExtension(const std::string& ext)
{
  return ext == ".vtp" || ext == ".vtk" || ext == ".ply";
}

void writeMesh(vtkPolyData* mesh, const std::string& path)
{
  const std::string ext = meshExtension(path);
  if (!isWritableMeshExtension(ext))
    throw std::runtime_error(path + ": unknown mesh format '" + ext +
                             "' (expected .vtp, .vtk or .ply)");
  writeFileAtomically(path,
                      [&](const std::string& tmp)
                      {
                        VtkErrorCapture capture; // VTK tells why a write failed only by printing it
                        int ok = 0;
                        if (ext == ".vtp")
                        {
                          vtkNew<vtkXMLPolyDataWriter> w;
                          w->SetFileName(tmp.c_str());
                          w->SetInputData(mesh);
                          w->SetDataModeToAppended();
                          w->SetCompressorTypeToZLib();
                          w->EncodeAppendedDataOff();
                          ok = w->Write();
                        }
                        else if (ext == ".vtk")
                        {
                          vtkNew<vtkPolyDataWriter> w;
                          w->SetFileName(tmp.c_str());
                          w->SetInputData(mesh);
                          w->SetFileVersion(
                              42); // 4.2: what pre-9.0 readers and most tools understand
                          w->SetFileTypeToBinary();
                          ok = w->Write();
                        }
                        else
                        {
                          vtkNew<vtkPLYWriter> w;
                          w->SetFileName(tmp.c_str());
                          w->SetInputData(mesh);
                          w->SetFileTypeToBinary();
                          if (mesh->GetPointData()->GetArray("BaseColor"))
                          {
                            w->SetArrayName("BaseColor");
                            w->SetColorModeToDefault();
                          }
                          // VTK 9.1's PLY writer does not check its writes: a full disk leaves a
                          // short file and a success code, so the length is checked before the
                          // rename.
                          ok = w->Write() && plyFileIsComplete(tmp, mesh);
                        }
                        // VTK writers report failure (a full disk among them) through their return
                        // value.
                        std::string why = capture.firstError();
                        if (!ok || !why.empty())
                        {
                          if (why.empty() || why.find("returned failure") != std::string::npos)
                            why = "the file could not be written completely (disk full?)";
                          // "Ran out of disk space; deleting file: ./.face.tmp123.vtk": the
                          // temporary is ours.
                          why = why.substr(0, why.find("; deleting"));
                          throw std::runtime_error(path + ": write failed: " + why);
                        }
                      });
}

namespace
{
template <class Reader>
vtkSmartPointer<vtkPolyData> runReader(Reader* r, const std::string& path, const char* what)
{
  VtkErrorCapture capture;
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* out = r->GetOutput();
  const std::string reason = capture.firstError();
  if (r->GetErrorCode() != 0 || !out || !reason.empty())
    throw InputError(path, 0,
                     std::string("could not be parsed as ") + what +
                         (reason.empty() ? std::string() : " (VTK: " + reason + ")"));
  return out;
}
} // namespace

// Sanitizer runtimes (sanitizer builds, fuzzing) define this; elsewhere it stays null.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace
{
/// The VTK reader itself (no checks beyond VTK's own).
vtkSmartPointer<vtkPolyData> readDirect(const std::string& path, const std::string& ext)
{
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> r;
    {
      VtkErrorCapture capture;
      if (!r->CanReadFile(path.c_str())) throw InputError(path, 0, "not a VTK XML PolyData file");
    }
    return runReader(r.Get(), path, "VTK XML PolyData");
  }
  if (ext == ".ply")
  {
    vtkNew<vtkPLYReader> r;
    {
      VtkErrorCapture capture;
      if (!r->CanReadFile(path.c_str())) throw InputError(path, 0, "not a PLY file");
    }
    return runReader(r.Get(), path, "PLY");
  }
  vtkNew<vtkPolyDataReader> r;
  {
    VtkErrorCapture capture;
    r->SetFileName(path.c_str());
    if (!r->IsFilePolyData()) throw InputError(path, 0, "not a legacy VTK polydata file");
  }
  return runReader(r.Get(), path, "legacy VTK polydata");
}

int readTimeoutSeconds()
{
  const char* env = std::getenv("SFAE_MODEL_READ_TIMEOUT");
  const int s = env ? std::atoi(env) : 0;
  return s > 0 ? s : 60;
}

/// VTK 9.1's readers crash or hang on some malformed files (found by fuzzing: a legacy file
/// that ends after "FIELD" makes vtkDataReader::ReadString dereference null; a compressed VTP
/// block claiming 2^32 blocks spins for minutes). So the reader runs in a child process, which
/// sends back the mesh (sfaeMeshTransfer.h: not VTK XML, which VTK can fail to read back) or
/// the error's text; a crash or a time-out of the child becomes an InputError naming the file.
vtkSmartPointer<vtkPolyData> readInChildProcess(const std::string& path, const std::string& ext)
{
  int fds[2];
  if (::pipe(fds) != 0) return readDirect(path, ext); // no pipe: read here, unprotected
  const int timeout = readTimeoutSeconds();
  const pid_t pid = ::fork();
  if (pid < 0)
  {
    ::close(fds[0]);
    ::close(fds[1]);
    return readDirect(path, ext);
  }
  if (pid == 0)
  {
    ::close(fds[0]);
    // A crash here is reported by the parent: the parent's own crash handlers (libFuzzer's,
    // which would write a crash report for the parent) must not run in the child.
    if (__sanitizer_set_death_callback)
      __sanitizer_set_death_callback(nullptr);
    else
    {
      // A file claiming 10^9 points makes VTK allocate (and touch) gigabytes before it finds
      // the data missing; capped, the allocation fails at once and VTK reports it. Generous:
      // 1 GiB, or 64 bytes of memory per byte of file. (Not under the sanitizers, which
      // reserve terabytes of address space for their shadow memory.)
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(path, ec);
      const rlim_t cap = std::max<rlim_t>(rlim_t(1) << 30, ec ? 0 : rlim_t(size) * 64);
      const rlimit limit{cap, cap};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    std::signal(SIGALRM, SIG_DFL);
    ::alarm(static_cast<unsigned>(timeout));
    std::string reply;
    try
    {
      reply = "M" + packMesh(readDirect(path, ext));
    }
    catch (const InputError& e)
    {
      reply = "E" + e.message();
    }
    catch (const std::exception& e)
    {
      reply = std::string("E") + e.what();
    }
    for (std::size_t sent = 0; sent < reply.size();)
    {
      const ssize_t n = ::write(fds[1], reply.data() + sent, reply.size() - sent);
      if (n <= 0) ::_exit(3);
      sent += static_cast<std::size_t>(n);
    }
    ::_exit(0); // no atexit handlers, no leak check of the parent's copy
  }
  ::close(fds[1]);
  std::string reply;
  char buffer[65536];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;)
  {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    reply.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    throw InputError(path, 0,
                     "reading did not finish within " + std::to_string(timeout) +
                         " s (a damaged file? SFAE_MODEL_READ_TIMEOUT sets the limit)");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || reply.empty())
    throw InputError(path, 0,
                     "could not be read: VTK's reader failed on it (" +
                         (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                              : "exit " + std::to_string(WEXITSTATUS(status))) +
                         "): the file is damaged or not a " +
                         std::string(ext == ".ply" ? "PLY" : "VTK") + " file");
  if (reply[0] == 'E') throw InputError(path, 0, reply.substr(1));
  vtkSmartPointer<vtkPolyData> mesh = unpackMesh(reply.substr(1));
  if (!mesh) throw InputError(path, 0, "could not be read (the reader's result did not arrive)");
  return mesh;
}
} // namespace

vtkSmartPointer<vtkPolyData> readMeshFile(const std::string& path)
{
  checkReadableFile(path, "a mesh file (.vtp, .vtk or .ply)");
  const std::string ext = meshExtension(path);
  if (ext != ".vtp" && ext != ".vtk" && ext != ".ply")
    throw InputError(path, 0, "unknown mesh format '" + ext + "' (expected .vtp, .vtk or .ply)");
  if (ext == ".ply") checkPlyBodyLength(path); // before VTK believes the header's counts
  return readInChildProcess(path, ext);
}

vtkSmartPointer<vtkPolyData> readModelMesh(const std::string& path, std::vector<Warning>* warnings)
{
  checkReadableFile(path, "a model file (.vtp or .vtk)");
  vtkSmartPointer<vtkPolyData> mesh = readMeshFile(path);
  checkFaceModel(mesh, path, warnings);
  return mesh;
}

} // namespace sfae
