// debug.cpp — debug layer, info-queue messages, PIX markers, names (see debug.h).
#include "debug.h"

#include <atomic>
#include <cstdio>
#include <vector>

namespace bl::d3d12 {

namespace {
std::atomic<uint32_t> g_errors{0};

void report(D3D12_MESSAGE_SEVERITY severity, const char* text) {
  if (severity == D3D12_MESSAGE_SEVERITY_INFO || severity == D3D12_MESSAGE_SEVERITY_MESSAGE) return;
  const bool error =
      severity == D3D12_MESSAGE_SEVERITY_ERROR || severity == D3D12_MESSAGE_SEVERITY_CORRUPTION;
  if (error) ++g_errors;
  std::fprintf(stderr, "D3D12 debug layer %s: %s\n", error ? "error" : "warning", text);
}

void CALLBACK onMessage(D3D12_MESSAGE_CATEGORY, D3D12_MESSAGE_SEVERITY severity, D3D12_MESSAGE_ID,
                        LPCSTR description, void*) {
  report(severity, description);
}
}  // namespace

std::string hresultText(HRESULT hr) {
  const char* name = nullptr;
  switch (hr) {
    case E_OUTOFMEMORY:
      name = "E_OUTOFMEMORY";
      break;
    case E_INVALIDARG:
      name = "E_INVALIDARG";
      break;
    case E_NOINTERFACE:
      name = "E_NOINTERFACE";
      break;
    case E_FAIL:
      name = "E_FAIL";
      break;
    case DXGI_ERROR_DEVICE_REMOVED:
      name = "DXGI_ERROR_DEVICE_REMOVED";
      break;
    case DXGI_ERROR_DEVICE_HUNG:
      name = "DXGI_ERROR_DEVICE_HUNG";
      break;
    case DXGI_ERROR_DEVICE_RESET:
      name = "DXGI_ERROR_DEVICE_RESET";
      break;
    case DXGI_ERROR_UNSUPPORTED:
      name = "DXGI_ERROR_UNSUPPORTED";
      break;
    case DXGI_ERROR_NOT_FOUND:
      name = "DXGI_ERROR_NOT_FOUND";
      break;
    default:
      break;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "0x%08lx", static_cast<unsigned long>(hr));
  return name ? std::string(name) + " (" + buf + ")" : std::string(buf);
}

std::wstring widen(const std::string& s) {
  if (s.empty()) return {};
  int n = MultiByteToWideChar(CP_UTF8, 0, s.data(), int(s.size()), nullptr, 0);
  std::wstring out(size_t(n), L'\0');
  MultiByteToWideChar(CP_UTF8, 0, s.data(), int(s.size()), out.data(), n);
  return out;
}

std::string narrow(const wchar_t* s) {
  int n = WideCharToMultiByte(CP_UTF8, 0, s, -1, nullptr, 0, nullptr, nullptr);
  if (n <= 1) return {};
  std::string out(size_t(n - 1), '\0');
  WideCharToMultiByte(CP_UTF8, 0, s, -1, out.data(), n, nullptr, nullptr);
  return out;
}

void setName(ID3D12Object* object, const std::string& name) {
  if (object) object->SetName(widen(name).c_str());
}

Result<bool> enableDebugLayer(bool requested) {
  bool wanted = requested;
#ifndef NDEBUG
  wanted = true;  // debug builds validate whenever the layer is installed
#endif
  if (!wanted) return false;
  ComPtr<ID3D12Debug> debug;
  HRESULT hr = D3D12GetDebugInterface(IID_PPV_ARGS(&debug));
  if (FAILED(hr)) {
    if (!requested) return false;  // a debug build without the layer: run without it
    return Error{
        "--validation: the D3D12 debug layer is not installed (Settings > Optional "
        "features > Graphics Tools): " +
        hresultText(hr)};
  }
  debug->EnableDebugLayer();
  ComPtr<ID3D12Debug1> debug1;
  if (SUCCEEDED(debug.As(&debug1))) debug1->SetEnableGPUBasedValidation(TRUE);
  return true;
}

void installMessageHandler(ID3D12Device* device) {
  ComPtr<ID3D12InfoQueue> queue;
  if (FAILED(device->QueryInterface(IID_PPV_ARGS(&queue)))) return;  // no debug layer
  queue->SetBreakOnSeverity(D3D12_MESSAGE_SEVERITY_ERROR, FALSE);
  queue->SetBreakOnSeverity(D3D12_MESSAGE_SEVERITY_CORRUPTION, FALSE);
  ComPtr<ID3D12InfoQueue1> queue1;
  if (SUCCEEDED(queue.As(&queue1))) {
    DWORD cookie = 0;
    if (SUCCEEDED(queue1->RegisterMessageCallback(onMessage, D3D12_MESSAGE_CALLBACK_FLAG_NONE,
                                                  nullptr, &cookie)))
      return;
  }
}

void drainMessages(ID3D12Device* device) {
  ComPtr<ID3D12InfoQueue> queue;
  if (FAILED(device->QueryInterface(IID_PPV_ARGS(&queue)))) return;
  ComPtr<ID3D12InfoQueue1> queue1;
  if (SUCCEEDED(queue.As(&queue1))) return;  // the callback reported them already
  const UINT64 n = queue->GetNumStoredMessages();
  for (UINT64 i = 0; i < n; ++i) {
    SIZE_T bytes = 0;
    if (FAILED(queue->GetMessage(i, nullptr, &bytes)) || bytes == 0) continue;
    std::vector<uint8_t> storage(bytes);
    auto* message = reinterpret_cast<D3D12_MESSAGE*>(storage.data());
    if (SUCCEEDED(queue->GetMessage(i, message, &bytes)))
      report(message->Severity, message->pDescription);
  }
  queue->ClearStoredMessages();
}

uint32_t debugLayerErrorCount() {
  return g_errors.load();
}

// PIX reads BeginEvent(metadata 1 = ANSI string, data, size) markers.
void beginEvent(ID3D12GraphicsCommandList* list, const std::string& label) {
  list->BeginEvent(1, label.c_str(), UINT(label.size() + 1));
}
void endEvent(ID3D12GraphicsCommandList* list) {
  list->EndEvent();
}

}  // namespace bl::d3d12
