"""GL-SeqNet, its losses and its checkpoint files; they import no other export code."""
