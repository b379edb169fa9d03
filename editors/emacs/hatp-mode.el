;;; hatp-mode.el --- Major mode for HATP/EHDA .hatp domains  -*- lexical-binding: t; -*-

;; A minimal mode: syntax table (// and /* */ comments), font-lock for the keywords and
;; declared names, brace-based indentation, `M-x compile' through `hatp check --format gnu'
;; (whose lines compilation-mode reads as they are), and the eglot entry that runs `hatp lsp'
;; for diagnostics, hover, outline (imenu), definitions, references and completion.
;; docs/editors.md explains the set-up.

;;; Code:

(defgroup hatp nil
  "Editing HATP/EHDA .hatp domains."
  :group 'languages)

(defcustom hatp-program "hatp"
  "The hatp program: used by `compile' and by eglot (`hatp lsp')."
  :type 'string)

(defcustom hatp-indent-offset 2
  "Indentation of a level of braces in `hatp-mode'."
  :type 'integer)

(defconst hatp--declaration-keywords
  '("domain" "place" "type" "object" "enum" "agent" "attribute" "action" "task" "method" "trigger"
    "communicate" "extern" "function" "problem" "sweep"))

(defconst hatp--clause-keywords
  '("pre" "done" "effect" "cost" "init" "belief" "agenda" "first" "vary" "of" "about" "by" "when"
    "if" "else" "exists" "forall" "and" "or" "not"))

(defconst hatp--modifier-keywords
  '("controllable" "uncontrollable" "observable" "inferable" "hidden"))

(defconst hatp-font-lock-keywords
  `((,(regexp-opt hatp--declaration-keywords 'symbols) . font-lock-keyword-face)
    (,(regexp-opt hatp--clause-keywords 'symbols) . font-lock-builtin-face)
    (,(regexp-opt hatp--modifier-keywords 'symbols) . font-lock-type-face)
    ;; `at' and `position' are keywords only right after an observability word.
    ("\\_<\\(?:observable\\|inferable\\)\\s-+\\(at\\|position\\)\\_>" 1 font-lock-type-face)
    ;; `refutable', `weight' and `goal' are keywords only where the language reads them so:
    ;; closing an observability clause, after a method's name, starting a problem's clause.
    ("\\_<\\(refutable\\)\\s-*;" 1 font-lock-type-face)
    ("\\_<method\\s-+[A-Za-z_][A-Za-z0-9_]*\\s-+\\(weight\\)\\_>" 1 font-lock-builtin-face)
    ("^\\s-*\\(goal\\)\\s-+[^= \t]" 1 font-lock-builtin-face)
    ;; After a top-level `cost': `wait', `idle' and `delay'.
    ("\\_<cost\\s-+\\(wait\\|idle\\|delay\\)\\_>" 1 font-lock-builtin-face)
    (,(regexp-opt '("bool" "int") 'symbols) . font-lock-type-face)
    (,(regexp-opt '("true" "false" "self") 'symbols) . font-lock-constant-face)
    ("\\_<\\(?:action\\|task\\|trigger\\|method\\|function\\)\\s-+\\([A-Za-z_][A-Za-z0-9_]*\\)"
     1 font-lock-function-name-face)
    ("\\_<\\(?:domain\\|type\\|enum\\|problem\\|sweep\\)\\s-+\\([A-Za-z_][A-Za-z0-9_]*\\)"
     1 font-lock-type-face)
    ("\\_<attribute\\s-+\\([A-Za-z_][A-Za-z0-9_]*\\)" 1 font-lock-variable-name-face))
  "Highlighting for `hatp-mode'.")

(defvar hatp-mode-syntax-table
  (let ((table (make-syntax-table)))
    (modify-syntax-entry ?_ "_" table)
    ;; // to end of line, and /* ... */ (not nested), as in C.
    (modify-syntax-entry ?/ ". 124b" table)
    (modify-syntax-entry ?* ". 23" table)
    (modify-syntax-entry ?\n "> b" table)
    (dolist (char '(?= ?< ?> ?+ ?- ?| ?!))
      (modify-syntax-entry char "." table))
    table)
  "Syntax table for `hatp-mode'.")

(defun hatp-indent-line ()
  "Indent the current line by the depth of the braces and parentheses around it."
  (interactive)
  (let* ((depth (save-excursion
                  (back-to-indentation)
                  (let ((level (car (syntax-ppss))))
                    (if (looking-at "[})]") (1- level) level))))
         (column (* hatp-indent-offset (max depth 0)))
         (from-end (- (point-max) (point))))
    (indent-line-to column)
    ;; Keep the cursor where it was relative to the text, unless it sat in the indentation.
    (when (> (- (point-max) from-end) (point))
      (goto-char (- (point-max) from-end)))))

;;;###autoload
(define-derived-mode hatp-mode prog-mode "HATP"
  "Major mode for HATP/EHDA .hatp domains."
  :syntax-table hatp-mode-syntax-table
  (setq-local comment-start "// ")
  (setq-local comment-end "")
  (setq-local comment-start-skip "//+\\s-*")
  (setq-local font-lock-defaults '(hatp-font-lock-keywords))
  (setq-local indent-line-function #'hatp-indent-line)
  (setq-local compile-command
              (concat hatp-program " check --format gnu "
                      (if buffer-file-name (shell-quote-argument (file-name-nondirectory buffer-file-name)) ""))))

;;;###autoload
(add-to-list 'auto-mode-alist '("\\.hatp\\'" . hatp-mode))

;; eglot (built into Emacs 29; the elpa-eglot package or M-x package-install before): `M-x eglot'
;; in a .hatp buffer starts `hatp lsp'.
(with-eval-after-load 'eglot
  (add-to-list 'eglot-server-programs `(hatp-mode . (,hatp-program "lsp"))))

(provide 'hatp-mode)
;;; hatp-mode.el ends here
