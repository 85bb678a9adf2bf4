//! Registry of exported models.
