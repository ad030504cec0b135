<!-- expect: expected a <robot> element at the top of the URDF, got an empty document -->
