# expect: invalid YAML: unexpected "," after the document
,
