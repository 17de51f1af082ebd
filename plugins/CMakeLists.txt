# Action-primitive and checker plugins, each built as an outside plugin would be.
