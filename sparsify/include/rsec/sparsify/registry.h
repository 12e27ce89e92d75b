#pragma once
// The registry of sparsification methods: the built-in ones (registry.cpp,
// one line each) and any a program adds before its first use.
#include <string>
#include <deque>
#include <vector>

#include "rsec/sparsify/method.h"

namespace rsec::sparsify {

// In their order (the help's and the batch's): the built-ins, then those added.
const std::deque<Method>& methods();
// SettingsError listing the names.
const Method& methodNamed(const std::string& name);
std::vector<std::string> methodNames();
// Adds a method after the built-ins (SettingsError when the name is taken);
// the methods already there stay where they are.
// Call it before a thread reads the registry, as a static initializer does.
void registerMethod(Method method);

}  // namespace rsec::sparsify
