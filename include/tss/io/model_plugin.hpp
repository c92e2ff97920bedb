#pragma once
// What a model brings to the I/O layer, so that the command, the Python package and the tests
// can build it from a built-in name or a file without naming it. A plug-in is a struct:
//
//   struct MyPlugin {
//     using Source = ...;                  // what its file describes (tables, a configuration)
//     using Models = std::tuple<...>;      // the model types it builds (alternatives of AnyModel)
//     static constexpr const char* kFileKind = "my_model";  // its files say `model: my_model`
//                                         // ("": files without a model key; nullptr: no files,
//                                         // models built in the program: models/function)
//     static std::vector<std::string> builtin_names();      // shipped data/models/NAME.yaml
//     static Source load_file(const std::string& path);     // throws InputError
//     static const std::string& name(const Source&);
//     static model::ControlLimits& limits(Source&);         // a maneuver may override the rates
//     // The model to fly about trim_speed_mps (std::variant over Models).
//     static std::variant<...> make(const Source&, double trim_speed_mps,
//     model::ConditionSelection);
//     // Why the model cannot be flown about this trim speed from this initial speed, or "".
//     static std::string trim_speed_problem(const Source&, double trim_speed_mps,
//                                           bool trim_speed_given, double initial_speed_mps,
//                                           model::ConditionSelection);
//     // What only this model knows about a converged trim (the trim report's extra
//     // entries, by dotted path: "rotor.total_power_kW"), for each of its Models, in the
//     // trim's air (nullptr: calm ISA sea-level air); may be empty.
//     static std::vector<ReportValue> trim_details(const Model&, const model::StateOf<Model>&,
//                                                  const core::Control&, const env::LocalAir*);
//   };
//
// in its model's folder (include/tss/models/NAME/plugin.hpp), and one line in
// tss/models/model_plugins.hpp. The types below turn that list into the variants.
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>

namespace tss::io {

// One entry a plug-in adds to a report: its dotted path in the JSON object and its value.
struct ReportValue {
  std::string path;
  double value = 0.0;
};

}  // namespace tss::io

namespace tss::io::detail {

template <typename... Tuples>
struct TupleCat;
template <typename... A>
struct TupleCat<std::tuple<A...>> {
  using type = std::tuple<A...>;
};
template <typename... A, typename... B, typename... Rest>
struct TupleCat<std::tuple<A...>, std::tuple<B...>, Rest...> {
  using type = typename TupleCat<std::tuple<A..., B...>, Rest...>::type;
};

template <typename Tuple>
struct VariantOf;
template <typename... T>
struct VariantOf<std::tuple<T...>> {
  using type = std::variant<T...>;
};

// std::variant of every plug-in's Models, and of every plug-in's Source.
template <typename Plugins>
struct PluginVariants;
template <typename... P>
struct PluginVariants<std::tuple<P...>> {
  using Models = typename VariantOf<typename TupleCat<typename P::Models...>::type>::type;
  using Sources = std::variant<typename P::Source...>;
};

// The plug-in whose Source is S.
template <typename S, typename Plugins>
struct PluginOfSource;
template <typename S, typename P, typename... Rest>
struct PluginOfSource<S, std::tuple<P, Rest...>> {
  using type = std::conditional_t<std::is_same_v<S, typename P::Source>, P,
                                  typename PluginOfSource<S, std::tuple<Rest...>>::type>;
};
template <typename S>
struct PluginOfSource<S, std::tuple<>> {
  using type = void;
};

// The plug-in whose Models include M.
template <typename M, typename Tuple>
struct TupleHas;
template <typename M, typename... T>
struct TupleHas<M, std::tuple<T...>> : std::bool_constant<(std::is_same_v<M, T> || ...)> {};
template <typename M, typename Plugins>
struct PluginOfModel;
template <typename M, typename P, typename... Rest>
struct PluginOfModel<M, std::tuple<P, Rest...>> {
  using type = std::conditional_t<TupleHas<M, typename P::Models>::value, P,
                                  typename PluginOfModel<M, std::tuple<Rest...>>::type>;
};
template <typename M>
struct PluginOfModel<M, std::tuple<>> {
  using type = void;
};

}  // namespace tss::io::detail
