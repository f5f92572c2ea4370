-- Drives `mdesc lsp` from Neovim's built-in LSP client (Neovim 0.7 and later), headless:
-- opens a domain with a mistake, waits for its diagnostic, applies the quick fix, asks for
-- hover, completion, definition, rename and formatting, and stops the server. Every answer
-- goes to $MDESC_OUT as JSON; tests/lsp/neovim_test.cpp checks them.
--
--   MDESC_BIN=build/bin/mdesc MDESC_DOMAIN=/tmp/x/demo.pddl MDESC_OUT=/tmp/x/out.json \
--     nvim --headless --clean -u NONE -c 'luafile tests/lsp/nvim_e2e.lua'
local results = { steps = {} }
local out = os.getenv('MDESC_OUT')

local function finish(failed)
  local f = assert(io.open(out, 'w'))
  f:write(vim.fn.json_encode(results))
  f:close()
  vim.cmd(failed and 'cquit!' or 'qall!')
end

local function run()
  local file = os.getenv('MDESC_DOMAIN')
  vim.cmd('edit ' .. vim.fn.fnameescape(file))
  local buf = vim.api.nvim_get_current_buf()
  local exited = nil
  local id = vim.lsp.start_client({
    name = 'mdesc',
    cmd = { os.getenv('MDESC_BIN'), 'lsp' },
    root_dir = vim.fn.fnamemodify(file, ':h'),
    on_exit = function(code) exited = code end,
  })
  assert(id, 'the client did not start')
  vim.lsp.buf_attach_client(buf, id)
  local uri = vim.uri_from_bufnr(buf)

  -- Where `needle` first occurs in the buffer (0-based line and column; the text is ASCII).
  local function find(needle, nth)
    nth = nth or 1
    for l, line in ipairs(vim.api.nvim_buf_get_lines(buf, 0, -1, false)) do
      local from = 1
      while true do
        local c = string.find(line, needle, from, true)
        if not c then break end
        nth = nth - 1
        if nth == 0 then return { line = l - 1, character = c - 1 } end
        from = c + 1
      end
    end
    error('not in the buffer: ' .. needle)
  end
  local function request(method, params)
    local answers, err = vim.lsp.buf_request_sync(buf, method, params, 10000)
    assert(answers and answers[id], method .. ': no answer ' .. tostring(err))
    assert(not answers[id].error, method .. ': ' .. vim.inspect(answers[id].error))
    table.insert(results.steps, method)
    return answers[id].result
  end
  local function at(needle, nth)
    return { textDocument = { uri = uri }, position = find(needle, nth) }
  end
  local function diagnostics()
    local list = {}
    for _, d in ipairs(vim.diagnostic.get(buf)) do
      local code = d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code)
      table.insert(list, { lnum = d.lnum, col = d.col, message = d.message, code = code,
                           severity = d.severity })
    end
    return list
  end

  assert(vim.wait(15000, function() return #vim.diagnostic.get(buf) > 0 end, 10), 'no diagnostics')
  results.diagnostics = diagnostics()

  local d = vim.diagnostic.get(buf)[1]
  local actions = request('textDocument/codeAction', {
    textDocument = { uri = uri },
    range = { start = { line = d.lnum, character = d.col },
              ['end'] = { line = d.end_lnum, character = d.end_col } },
    context = { diagnostics = {} },
  })
  results.action_title = actions[1].title
  vim.lsp.util.apply_workspace_edit(actions[1].edit, 'utf-16')
  results.fixed = vim.wait(15000, function() return #vim.diagnostic.get(buf) == 0 end, 10)
  results.diagnostics_after_fix = diagnostics()
  results.fixed_line = vim.api.nvim_buf_get_lines(buf, 12, 13, false)[1]

  results.hover = request('textDocument/hover', at('perpendicular-to')).contents.value

  local items = request('textDocument/completion', at('axis) (direction-of'))
  items = items.items or items
  results.completion = {}
  for _, item in ipairs(items) do table.insert(results.completion, item.label) end

  local def = request('textDocument/definition', at('on ?b ?s)'))
  if def[1] then def = def[1] end
  results.definition_line = def.range.start.line

  local p = at('?b - block ?s - surface)', 2)  -- pick's parameter (the first is a predicate's)
  p.newName = '?blk'
  vim.lsp.util.apply_workspace_edit(request('textDocument/rename', p), 'utf-16')

  local edits = request('textDocument/formatting',
                        { textDocument = { uri = uri }, options = { tabSize = 2, insertSpaces = true } })
  results.formatting_edits = #edits
  vim.lsp.util.apply_text_edits(edits, buf, 'utf-16')
  results.text = table.concat(vim.api.nvim_buf_get_lines(buf, 0, -1, false), '\n') .. '\n'

  vim.lsp.stop_client(id)
  results.stopped = vim.wait(10000, function() return exited ~= nil end, 10)
  results.exit_code = exited
end

local ok, err = pcall(run)
if not ok then results.error = tostring(err) end
finish(not ok)
