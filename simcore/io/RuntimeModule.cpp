// SPDX-License-Identifier: GPL-3.0-or-later
// RuntimeModule: dlopen of the run-time modules, relative to the executable.
#include "RuntimeModule.h"

#include "InstallLayout.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#ifndef GAITSYM_MODULE_DIR
#define GAITSYM_MODULE_DIR "../lib/gaitsym"
#endif

namespace gaitsym {

std::string runtimeModulePath(const std::string &fileName)
{
    const std::filesystem::path folder = executableFolder();
    return (folder / GAITSYM_MODULE_DIR / fileName).lexically_normal().string();
}

void *loadModuleSymbol(const std::string &fileName, const char *symbol, std::string &error)
{
    static std::mutex mutex;
    static std::map<std::string, void *> handles;
    const std::lock_guard<std::mutex> lock(mutex);
    const std::string path = runtimeModulePath(fileName);
    void *&handle = handles[path];
    if (!handle)
        handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char *reason = dlerror();
        error = "the module " + path + " could not be loaded (" +
                (reason ? reason : "unknown reason") + ")";
        return nullptr;
    }
    void *address = dlsym(handle, symbol);
    if (!address)
        error = "the module " + path + " has no entry point " + symbol +
                " (is it from another version of gaitsym?)";
    return address;
}

} // namespace gaitsym
