#pragma once
/// Internal to the experiment layer: the scalar number keys of a type, each a member of the
/// type's parameter struct with its option-schema row. One table gives the keys the reader
/// accepts, what the writer writes, the range the validator checks and the form's rows.

#include <string>
#include <vector>

#include "experiment/json/json_fields.h"
#include "experiment/schema/option_entry.h"

namespace bps::internal {

/// The key of a row: "plant.pole_mass" -> "pole_mass".
std::string KeyOf(const OptionEntry& row);

/// Throws ExperimentError(path, ...) unless `value` lies in the row's range, with the messages
/// of json/value_checks.h ("must be a finite number > 0, got -1"); a row without a range only
/// requires a finite number.
void CheckInRange(double value, const OptionEntry& row, const std::string& path);
/// The same for an integer row ("must be an integer >= 1, got 0").
void CheckInRange(int value, const OptionEntry& row, const std::string& path);

template <class P>
struct NumberField {
  OptionEntry row;
  double P::*member;
};

template <class P>
std::vector<std::string> KeysOf(const std::vector<NumberField<P>>& fields) {
  std::vector<std::string> keys;
  for (const NumberField<P>& field : fields) keys.push_back(KeyOf(field.row));
  return keys;
}

template <class P>
std::vector<OptionEntry> RowsOf(const std::vector<NumberField<P>>& fields) {
  std::vector<OptionEntry> rows;
  for (const NumberField<P>& field : fields) rows.push_back(field.row);
  return rows;
}

/// Reads each present key into `parameters` (absent keys keep their value, the default).
template <class P>
void ReadNumberFields(const std::vector<NumberField<P>>& fields, const ObjectFields& object,
                      P& parameters) {
  for (const NumberField<P>& field : fields) {
    const std::string key = KeyOf(field.row);
    if (const Json* value = object.Find(key)) {
      parameters.*field.member = ReadNumber(*value, object.PathOf(key));
    }
  }
}

template <class P>
void WriteNumberFields(const std::vector<NumberField<P>>& fields, const P& parameters,
                       Json& json) {
  for (const NumberField<P>& field : fields) json[KeyOf(field.row)] = parameters.*field.member;
}

template <class P>
void CheckNumberFields(const std::vector<NumberField<P>>& fields, const P& parameters) {
  for (const NumberField<P>& field : fields) {
    CheckInRange(parameters.*field.member, field.row, field.row.path);
  }
}

}  // namespace bps::internal
