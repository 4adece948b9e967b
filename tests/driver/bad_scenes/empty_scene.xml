<!-- expect: cannot read scene -->
<!-- expect: An empty XML std::string or file was specified -->
<!-- An empty scene: comments only, no root element. Teuchos gives the same message for a 0-byte file. -->
