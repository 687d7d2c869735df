#pragma once
// Checks of a plant's physical parameters, shared by the plants' constructors. They throw
// InvalidArgument "<Owner>: <name> must be positive and finite, got <value>".
namespace pilco {

void requirePositiveParameter(const char* owner, const char* name, double value);
void requireNonNegativeParameter(const char* owner, const char* name, double value);

}  // namespace pilco
