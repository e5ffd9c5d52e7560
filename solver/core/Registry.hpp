#pragma once
// A registry of named types that add themselves from static objects in their own source files (effects, function
// objects), so that adding a type edits no central list. The shared library libsluice.so holds the one instance
// of each registry: Registry.cpp instantiates them there.
#include <algorithm>
#include <string>
#include <vector>

namespace sluice {

template <class Type> class Registry {
public:
    static void add(Type type) { all().push_back(std::move(type)); }
    static const Type* find(const std::string& name) {
        for (const auto& t : all())
            if (t.name == name) return &t;
        return nullptr;
    }
    // By name: registration order follows static initialisation, which no one should depend on.
    static std::vector<const Type*> sorted() {
        std::vector<const Type*> out;
        for (const auto& t : all()) out.push_back(&t);
        std::sort(out.begin(), out.end(), [](auto a, auto b) { return a->name < b->name; });
        return out;
    }
    static std::vector<std::string> names() {
        std::vector<std::string> out;
        for (const Type* t : sorted()) out.push_back(t->name);
        return out;
    }

private:
    static std::vector<Type>& all();
};

} // namespace sluice
