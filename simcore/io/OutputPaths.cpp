// SPDX-License-Identifier: GPL-3.0-or-later
// OutputPaths: whether a file name from a model file stays inside the output folder.
#include "OutputPaths.h"

#include <filesystem>
#include <system_error>

namespace gaitsym {

namespace fs = std::filesystem;

namespace {

// True when `inner` is `outer` followed by at least one more component.
bool strictlyInside(const fs::path &inner, const fs::path &outer)
{
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
        if (o->empty() && std::next(o) == outer.end())
            break; // a trailing separator
        if (i == inner.end() || *i != *o)
            return false;
    }
    for (; i != inner.end(); ++i)
        if (!i->empty())
            return true;
    return false;
}

// The path the kernel would reach: `..` and every symbolic link resolved in order, dangling
// links included (a writer opening one creates its target). Parts that do not exist are taken
// as they are. False after 40 links, as the kernel gives up (ELOOP).
bool resolveLikeTheKernel(const fs::path &path, fs::path &resolved, int &links)
{
    resolved = path.root_path();
    for (const fs::path &part : path.relative_path()) {
        if (part.empty() || part == ".")
            continue;
        if (part == "..") {
            resolved = resolved.parent_path();
            continue;
        }
        const fs::path next = resolved / part;
        std::error_code error;
        if (!fs::is_symlink(fs::symlink_status(next, error))) {
            resolved = next;
            continue;
        }
        if (++links > 40)
            return false;
        const fs::path target = fs::read_symlink(next, error);
        if (error)
            return false;
        fs::path through;
        if (!resolveLikeTheKernel(target.is_absolute() ? target : resolved / target, through,
                                  links))
            return false;
        resolved = through;
    }
    return true;
}

// The folder as the kernel reaches it, links in its own name followed.
fs::path resolvedFolderPath(const std::string &folder)
{
    std::error_code error;
    fs::path base = folder.empty() ? fs::current_path(error) : fs::absolute(folder, error);
    fs::path resolved;
    int links = 0;
    if (error || !resolveLikeTheKernel(base, resolved, links))
        return base.lexically_normal();
    return resolved;
}

} // namespace

std::string resolvedFolder(const std::string &folder)
{
    return resolvedFolderPath(folder).string();
}

std::string pathLeavesFolder(const std::string &path, const std::string &folder)
{
    const fs::path given(path);
    if (given.is_absolute())
        return "is an absolute path";
    const fs::path base = resolvedFolderPath(folder);
    const fs::path lexical = (base / given).lexically_normal();
    if (lexical == base || (base / "").lexically_normal() == lexical)
        return "names the output folder itself, not a file in it";
    if (!strictlyInside(lexical, base))
        return "leaves the output folder through ..";
    fs::path target;
    int links = 0;
    if (!resolveLikeTheKernel(base / given, target, links))
        return "goes through a loop of symbolic links";
    if (!strictlyInside(target, base))
        return "leads out of the output folder through a symbolic link, to " + target.string();
    return {};
}

} // namespace gaitsym
