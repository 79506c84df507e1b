// A well-behaved plugin: "constant" returns its parameter (and, SDK 1.1, declares itself the
// base regulariser and counts its prepare() calls); "nan-after-two" returns NaN from its
// third call on (to test that the host disables a plugin that returns NaN).
#include <zoomorph/sdk/Plugin.h>

#include <limits>

namespace {
class Constant final : public zm::sdk::EnergyTerm {
public:
    std::string id() const override { return "constant"; }
    std::string label() const override { return "Constant"; }
    zm::sdk::ParameterSchema parameters() const override {
        zm::sdk::ParameterSpec p;
        p.name = "value";
        p.label = "Value";
        p.help = "the value returned";
        p.defaultValue = 2.5;
        p.minimum = 0;
        p.maximum = 10;
        return {p};
    }
    double evaluate(zm::sdk::EvaluationContext&, const zm::sdk::ParameterValues& v) override {
        return v.get("value", 2.5) + 1000 * prepared_;
    }
    bool isBaseRegulariser() const override { return true; }
    /// Prepared: evaluate() adds 1000 per prepare() call, so a test sees how often it came.
    void prepare(zm::sdk::EvaluationContext&, const zm::sdk::ParameterValues&) override { ++prepared_; }

private:
    int prepared_ = 0;
};
class NanAfterTwo final : public zm::sdk::EnergyTerm {
    int calls_ = 0;
public:
    std::string id() const override { return "nan-after-two"; }
    std::string label() const override { return "NaN after two calls"; }
    double evaluate(zm::sdk::EvaluationContext&, const zm::sdk::ParameterValues&) override {
        return ++calls_ > 2 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    }
};
}  // namespace

ZOOMORPH_PLUGIN(registrar->addEnergyTerm([] { return std::make_unique<Constant>(); });
                registrar->addEnergyTerm([] { return std::make_unique<NanAfterTwo>(); });)
